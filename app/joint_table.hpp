#pragma once
// What the joint panel shows of an arm, one row per movable joint: its angle against its limits
// and the torque the controller applies against the joint's effort limit. Computed here, without
// ImGui, so tests check the numbers the panel draws. No GUI code.
#include <string>
#include <vector>

#include "engine/robot/arm_sim.hpp"

namespace tactus::app {

struct JointRow {
  std::string name;
  double angle_deg = 0.0;
  bool limited = false;         // revolute: has limits; continuous: none (no bar)
  double lower_deg = 0.0;
  double upper_deg = 0.0;
  double limit_fraction = 0.5;  // where the angle sits: 0 at the lower limit, 1 at the upper
  double torque_nm = 0.0;
  double effort_nm = 0.0;       // 0: the URDF gives no effort limit
  double effort_fraction = 0.0; // |torque| / effort, 0 .. 1 (0 without an effort limit)
  bool near_limit = false;      // within `near_limit_deg` of a limit
};

// 0 at `lower`, 1 at `upper`, clamped to 0 .. 1 (a measured angle may overshoot a hinge limit by
// Bullet's slop); 0.5 for an empty range.
double fraction_between(double value, double lower, double upper);

// Rows in q order (the order of `robot info` and ArmSim::q()).
std::vector<JointRow> joint_rows(const robot::ArmSim& arm, double near_limit_deg = 5.0);

}  // namespace tactus::app
