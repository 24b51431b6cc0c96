#pragma once
// Fitting a taxel array's model to a set of presses (docs/sensors.md): foam stiffness and spread,
// the piezo law's a, b, c, a gain and an offset per taxel and the noise level, by Levenberg-
// Marquardt on the raw counts (and on the measured depths, where the log has them).
//   - Residuals: modelled minus measured counts of every taxel of every press; for presses with a
//     measured depth also (depth_model - depth) / depth_sigma_m, in the same units as one count.
//   - Gauge: a gain common to all taxels is nearly the law's a, so the gains are relative: a
//     residual weight * (mean gain - 1) holds their mean at 1.
//   - Noise: sqrt(mean squared count residual - 1/12), the ADC's rounding taken out.
//   - Identifiability: the standard error of each parameter from sigma^2 (J^T J)^+ at the
//     solution; a parameter is "not determined" when its Jacobian column is zero (the data never
//     excite it, e.g. a taxel never pressed) or its standard error exceeds the tolerance
//     below. The condition number of the column-normalised J^T J and its weakest direction are
//     reported too.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "algorithms/sensor_fit/press_model.hpp"

namespace tactus::sensor_fit {

struct FitOptions {
  int max_iterations = 60;
  double depth_sigma_m = 1e-5;   // a measured depth's weight: this error counts as much as one count
  double gauge_weight = 1e4;
  // Tolerances of "determined": standard error relative to the value (stiffness, spread, a, b)
  // or absolute (c in kPa, gains, offsets in counts).
  double rel_tolerance = 0.05;
  double c_tolerance_kpa = 0.5;
  double gain_tolerance = 0.05;
  double offset_tolerance_counts = 2.0;
};

struct ParameterReport {
  std::string name;       // "stiffness_kpa_per_mm", "spread_mm", "law_a", "law_b", "law_c_kpa", "gain[k]", "offset[k]"
  double start = 0.0;
  double value = 0.0;
  double std_error = 0.0;  // in the parameter's own unit
  bool determined = true;
  std::string why;        // when not determined
};

struct FitResult {
  SensorParams params;
  std::vector<ParameterReport> parameters;  // globals first, then gains, then offsets
  double rms_before_counts = 0.0;           // count residuals at the start
  double rms_after_counts = 0.0;
  Eigen::VectorXd press_rms_before, press_rms_after;  // per press
  Eigen::VectorXd depth_m;                  // modelled depth of every press at the solution
  int iterations = 0;
  double condition_number = 0.0;            // of the column-normalised J^T J (excited columns)
  std::vector<std::string> weakest_direction;  // parameters with the largest share of it
  int residuals = 0;                        // count residuals used
};

// Presses must all have `taxels()` counts. Throws std::invalid_argument on inconsistent input
// (the CLI checks files before).
FitResult fit_sensor(const PressModel& model, const std::vector<Press>& presses, const SensorParams& start,
                     const FitOptions& options = {});

// Count residuals (model - measured) of every press and taxel for `params` (presses x taxels).
Eigen::MatrixXd count_residuals(const PressModel& model, const std::vector<Press>& presses, const SensorParams& params);

}  // namespace tactus::sensor_fit
