#pragma once
// The read-out chain of a piezo-resistive matrix (thesis section 4.1): each cell's resistance R
// from the material law, the pull-down divider V_out = Vcc R_pd / (R + R_pd), a ratiometric ADC
// with seeded Gaussian noise, and the inverse chain the micro-controller applies to report kPa
// (detection threshold, saturation). Optional ghosting: with one column powered, current also
// flows through pressed cells of the same row and column (series paths), as in real matrices.
#include <Eigen/Core>

#include "algorithms/common/rng.hpp"
#include "engine/sensors/tactile_params.hpp"

namespace tactus::sensors {

class PiezoElectronics {
 public:
  explicit PiezoElectronics(const PiezoParams& params);

  // Resistance (ohm) of a cell under `pressure_kpa`; infinite at and below c.
  [[nodiscard]] double resistance_ohm(double pressure_kpa) const;
  [[nodiscard]] double pressure_from_resistance_kpa(double r_ohm) const;
  [[nodiscard]] int max_count() const { return max_count_; }
  // Noise-free ADC reading for a conductance (1/ohm) of the cell and its ghost paths.
  [[nodiscard]] double counts_from_conductance(double g_siemens) const;
  // What the micro-controller reports for a count: kPa after threshold and saturation.
  [[nodiscard]] double reported_pressure_kpa(int counts) const;

  // Converts one pad's true pressures (rows x cols, row-major) to ADC counts and reported kPa.
  // Allocates nothing once `conductance_scratch` has the pad's size.
  // `taxel_gain` and `taxel_offset_counts` (may be null: 1 and 0) scale and shift each taxel's
  // noise-free counts, the non-uniformity a calibration fit measures.
  void read_pad(const double* pressure_kpa, int rows, int cols, Rng& rng, int* adc_out, double* reported_kpa_out,
                Eigen::MatrixXd& conductance_scratch, const double* taxel_gain = nullptr,
                const double* taxel_offset_counts = nullptr) const;

 private:
  PiezoParams p_;
  int max_count_;
  int saturation_count_;  // counts at and above this read as saturation
};

}  // namespace tactus::sensors
