#pragma once
// The forward model of a taxel array pressed by an indenter, shared by `sensor synth-log` and
// `sensor fit` (docs/sensors.md). It is the simulator's pressure model for one pad written for a
// known indenter instead of a contact solver:
//   1. the indenter (a ball, or a flat round punch) stands at `position` and reaches `depth` into
//      the undeformed foam: local indentation delta(x, y) (capped at the foam thickness);
//   2. elastic foundation: local pressure k * delta, spread by a Gaussian of standard deviation
//      `spread` (load conserved), so the force is F = k * integral(delta) -- for a measured F the
//      depth is found by bisection;
//   3. each taxel reads the mean pressure over its area;
//   4. the read-out: piezo-resistive law P(R) = a R^-b + c, divider V = Vcc R_pd / (R + R_pd) and
//      ADC (`kPiezo`), or counts linear in the taxel's force (`kForce`); then a per-taxel gain and
//      offset on the counts, and clipping to the ADC's range.
// Sampled on a grid of at most 0.5 mm around the indenter, so the fit's numerical derivatives are smooth.
#include <Eigen/Core>
#include <vector>

namespace tactus::sensor_fit {

struct TaxelArray {
  Eigen::Matrix2Xd centers_m;  // pad frame, metres
  Eigen::Vector2d size_m{0.02, 0.02};  // each taxel's sensing area (width along x, height along y)
  [[nodiscard]] int taxels() const { return static_cast<int>(centers_m.cols()); }
};

enum class Chain { kPiezo, kForce };

// What a fit keeps fixed: the electronics' known parts.
struct ReadoutConstants {
  Chain chain = Chain::kPiezo;
  double foam_thickness_m = 0.005;
  double vcc_v = 5.0;
  double pulldown_ohm = 10000.0;
  int adc_bits = 10;
  double saturation_kpa = 100.0;     // piezo: the material does not respond beyond this
  double force_gain_counts_per_n = 100.0;  // force chain's nominal line
  double force_offset_counts = 0.0;
  [[nodiscard]] double max_count() const { return static_cast<double>((1L << adc_bits) - 1); }
};

// What a fit estimates.
struct SensorParams {
  double stiffness_kpa_per_mm = 20.0;
  double spread_m = 0.005;
  double a = 22620.0, b = 0.8724, c_kpa = 0.0;  // piezo law (unused by the force chain)
  Eigen::VectorXd gain;           // per taxel, multiplies the counts
  Eigen::VectorXd offset_counts;  // per taxel, added to the counts
  double noise_counts = 0.8;      // standard deviation of the count noise
};

enum class IndenterShape { kBall, kFlat };

struct Press {
  IndenterShape shape = IndenterShape::kBall;
  double radius_m = 0.01;
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();  // pad frame
  double force_n = 0.0;                                  // measured normal force
  double depth_m = -1.0;                                 // measured indentation; < 0: not measured
  Eigen::VectorXd counts;                                // raw frame, one count per taxel
};

class PressModel {
 public:
  PressModel(TaxelArray taxels, ReadoutConstants constants);

  [[nodiscard]] const TaxelArray& taxels() const { return taxels_; }
  [[nodiscard]] const ReadoutConstants& constants() const { return c_; }

  // Depth (m) at which the indenter carries `force_n` on foam of `stiffness`.
  [[nodiscard]] double depth_for_force(const Press& press, double stiffness_kpa_per_mm) const;
  // Mean pressure of every taxel (kPa) for the press at `depth_m`.
  void taxel_pressure(const Press& press, double depth_m, double stiffness_kpa_per_mm, double spread_m,
                      Eigen::VectorXd& out_kpa) const;
  // Noise-free counts of taxel `k` at `pressure_kpa` before gain and offset ("base counts").
  [[nodiscard]] double base_counts(double pressure_kpa, const SensorParams& p) const;
  // base -> gain, offset, clip to [0, max_count].
  [[nodiscard]] double counts(double pressure_kpa, const SensorParams& p, int k) const;

 private:
  struct Window {
    int n = 0;           // samples per axis
    double ds = 0.0;
    Eigen::Vector2d origin;  // sample (0, 0)
  };
  [[nodiscard]] Window window(const Press& press, double spread_m) const;
  [[nodiscard]] double indentation(const Press& press, double depth_m, const Eigen::Vector2d& at) const;

  TaxelArray taxels_;
  ReadoutConstants c_;
};

}  // namespace tactus::sensor_fit
