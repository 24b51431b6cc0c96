#pragma once
// One reading of the gripper's sensors, as the real hand's micro-controllers deliver it at about
// 50 Hz: both tactile matrices (pressure in kPa and raw ADC counts), the jaw opening and both
// accelerometers.
#include <Eigen/Core>
#include <array>

#include "algorithms/tactile/tactile_image.hpp"

namespace tactus::sensors {

struct TactileFrame {
  double t = 0.0;               // time stamp: end of the frame's column scan, seconds
  TactileImage pressure;        // kPa per cell as the electronics report it (layout: cell centres)
  Eigen::VectorXi adc;          // raw ADC counts, same order as pressure.pressure_kpa
  double opening_m = 0.0;       // jaw opening (potentiometer), metres
  std::array<Eigen::Vector3d, 2> accel_g{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};  // per jaw, hand frame
  // Ground truth the simulator knows and a real sensor does not (for tests and diagnostics).
  std::array<double, 2> normal_force_n{0.0, 0.0};  // solver's normal contact force on each pad
  // Shear channels (sensors with shear = true; empty otherwise): 2 x cells, each taxel's share of
  // its pad's friction force (hand-plane x, y; newtons), in proportion to the taxel's pressure.
  Eigen::Matrix2Xd shear_n;
  // Ground truth beside them: each pad's friction force from the solver (hand-plane x, y; N).
  std::array<Eigen::Vector2d, 2> friction_force_n{Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
};

}  // namespace tactus::sensors
