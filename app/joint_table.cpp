#include "app/joint_table.hpp"

#include <algorithm>
#include <cmath>

#include "algorithms/common/angles.hpp"

namespace tactus::app {

double fraction_between(double value, double lower, double upper) {
  if (!(upper > lower)) return 0.5;
  return std::clamp((value - lower) / (upper - lower), 0.0, 1.0);
}

std::vector<JointRow> joint_rows(const robot::ArmSim& arm, double near_limit_deg) {
  const robot::RobotModel& model = arm.model();
  const Eigen::VectorXd q = arm.q();
  const Eigen::VectorXd& tau = arm.torques();
  std::vector<JointRow> rows;
  rows.reserve(model.movable.size());
  for (int i = 0; i < model.dof(); ++i) {
    const robot::Joint& j = model.joints[static_cast<std::size_t>(model.movable[static_cast<std::size_t>(i)])];
    JointRow r;
    r.name = j.name;
    r.angle_deg = rad_to_deg(q[i]);
    r.limited = j.type != robot::JointType::kContinuous && std::isfinite(j.lower) && std::isfinite(j.upper);
    if (r.limited) {
      r.lower_deg = rad_to_deg(j.lower);
      r.upper_deg = rad_to_deg(j.upper);
      r.limit_fraction = fraction_between(r.angle_deg, r.lower_deg, r.upper_deg);
      r.near_limit = r.angle_deg < r.lower_deg + near_limit_deg || r.angle_deg > r.upper_deg - near_limit_deg;
    }
    r.torque_nm = i < tau.size() ? tau[i] : 0.0;
    r.effort_nm = j.effort;
    if (j.effort > 0.0) r.effort_fraction = std::min(1.0, std::abs(r.torque_nm) / j.effort);
    rows.push_back(std::move(r));
  }
  return rows;
}

}  // namespace tactus::app
