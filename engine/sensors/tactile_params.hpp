#pragma once
// Configuration of the simulated tactile matrices, with the defaults documented in
// docs/tactile-sensing.md (thesis section 4.1: 8 x 8 cells of 20 mm on 5 mm foam, 10-bit ADC
// through pull-down resistors, 1.8 kPa .. 100 kPa, about 50 Hz, pads shifted by half a cell).
#include <Eigen/Core>
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "algorithms/tactile/tactile_image.hpp"

namespace tactus::sensors {

// The cell grid of one pad. Rows run along hand-plane y, columns along x.
struct PadGrid {
  int rows = 8;
  int cols = 8;
  double pitch_x_m = 0.020;  // column spacing
  double pitch_y_m = 0.020;  // row spacing
  Eigen::Vector2d offset_m = Eigen::Vector2d::Zero();  // grid centre relative to the pad centre
  // Layouts that are not grids: explicit taxel centres (relative to offset_m, metres). When set,
  // the pad reports rows = 1, cols = centers_m.size(), and pitch_x_m, pitch_y_m are each taxel's
  // sensing area (width along x, height along y).
  std::vector<Eigen::Vector2d> centers_m;
  // Per-taxel raw-count gain and offset (a calibration fit, docs/sensors.md); empty = 1 and 0.
  std::vector<double> taxel_gain;
  std::vector<double> taxel_offset_counts;

  [[nodiscard]] bool explicit_centers() const { return !centers_m.empty(); }
  [[nodiscard]] int taxels() const { return explicit_centers() ? static_cast<int>(centers_m.size()) : rows * cols; }
  [[nodiscard]] int layout_rows() const { return explicit_centers() ? 1 : rows; }
  [[nodiscard]] int layout_cols() const { return explicit_centers() ? static_cast<int>(centers_m.size()) : cols; }
};

// The generic read-out: each taxel reports the normal force on its area, counts =
// gain_counts_per_n * F + offset_counts + noise, rounded and clipped to the ADC's range; the
// reported pressure is (counts - offset) / gain / area, and 0 below threshold_kpa.
struct ForceReadoutParams {
  double gain_counts_per_n = 100.0;
  double offset_counts = 0.0;
  int adc_bits = 12;
  double noise_counts = 0.5;  // standard deviation, counts
};

enum class ReadoutKind { kPiezo, kForce };

// Piezo-resistive cells read through a voltage divider: V_out = Vcc R_pd / (R + R_pd), and the
// material law P(R) = a R^-b + c (P in kPa, R in ohm; here b > 0, so pressure falls as resistance
// rises). Defaults: R = 50 kOhm at 1.8 kPa and 500 Ohm at 100 kPa.
struct PiezoParams {
  double vcc_v = 5.0;
  double pulldown_ohm = 10000.0;
  int adc_bits = 10;
  double a = 22620.0;   // kPa * ohm^b
  double b = 0.8724;
  double c_kpa = 0.0;
  double threshold_kpa = 1.8;    // smaller readings are reported as 0
  double saturation_kpa = 100.0; // larger pressures read as this
  double noise_counts = 0.8;     // standard deviation of the ADC noise, counts
  double crosstalk = 0.0;        // 0..1: weight of ghost paths through pressed cells of the same row/column
};

struct TactileSensorParams {
  std::array<PadGrid, 2> pads{};
  int samples_per_cell = 4;   // per axis: 4 x 4 penetration samples in every cell
  double spread_m = 0.005;    // standard deviation of the lateral spreading kernel (foam thickness)
  int border_cells = 1;       // the penetration field extends this many cells past the grid
  PiezoParams electronics{};
  bool column_scan = true;    // columns are read one after another during a frame
  double rate_hz = 50.0;
  double accel_range_g = 2.0; // BMA020: 2, 4 or 8
  int accel_bits = 10;
  double accel_noise_g = 0.004;
  double opening_range_m = 0.12;  // potentiometer span, read by a 10-bit ADC
  int opening_bits = 10;
  // From sensor files (docs/sensors.md); the defaults are the thesis's matrix.
  std::string sensor_name = "thesis-8x8";
  ReadoutKind readout = ReadoutKind::kPiezo;
  ForceReadoutParams force{};
  // Elastic-foundation modulus of the foam (pressure per indentation). The grasp simulation scales
  // pressure to the solver's contact force and does not use it; `sensor synth-log` and `sensor fit`
  // relate indentation depth to force with it.
  double foam_stiffness_kpa_per_mm = 20.0;
  double foam_thickness_m = 0.005;  // must equal the gripper's foam when the sensor is simulated
  // Shear channels: each taxel's share of the pad's tangential (friction) force, in proportion to
  // its pressure (TactileFrame::shear_n).
  bool shear = false;
};

// The layout (cell centres in the hand plane) the sensor reports for a gripper whose pad centres
// sit at +-pad_shift/2 in the hand plane.
std::shared_ptr<const SensorLayout> make_layout(const TactileSensorParams& params, const Eigen::Vector2d& pad_shift_m);

// Checks every field; throws InputError naming the field and the allowed range.
void validate(const TactileSensorParams& params);

}  // namespace tactus::sensors
