#pragma once
// Joint values that put a link at a pose: damped least squares on the 6-D pose error, with the
// remaining freedom (7 joints, 6 constraints) pulled towards a rest posture, inside the limits.
// Used to place an arm under a gripper that a scene puts somewhere in the world.
#include <Eigen/Geometry>

#include "engine/robot/robot_model.hpp"

namespace tactus::robot {

struct IkResult {
  Eigen::VectorXd q;
  double position_error_m = 0.0;
  double angle_error_rad = 0.0;
  bool converged = false;  // within 1e-6 m and 1e-6 rad
};

// `target` is the pose, in the base frame, of `link`'s frame moved by `tip_in_link`.
IkResult solve_ik(const RobotModel& robot, int link, const Eigen::Isometry3d& tip_in_link,
                  const Eigen::Isometry3d& target, const Eigen::VectorXd& rest_q, int max_iterations = 500);

}  // namespace tactus::robot
