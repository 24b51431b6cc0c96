#include "engine/robot/inverse_kinematics.hpp"

#include <algorithm>

namespace tactus::robot {

IkResult solve_ik(const RobotModel& robot, int link, const Eigen::Isometry3d& tip_in_link,
                  const Eigen::Isometry3d& target, const Eigen::VectorXd& rest_q, int max_iterations) {
  const int n = robot.dof();
  IkResult r;
  r.q = rest_q;
  constexpr double kDamping = 1e-3;      // keeps steps finite near singular postures
  constexpr double kRestGain = 0.05;     // per iteration, in the null space only
  for (int it = 0; it < max_iterations; ++it) {
    const auto poses = link_poses(robot, r.q);
    const Eigen::Isometry3d tip = poses[static_cast<std::size_t>(link)] * tip_in_link;
    const Eigen::Vector3d dp = target.translation() - tip.translation();
    const Eigen::AngleAxisd dr(target.linear() * tip.linear().transpose());
    r.position_error_m = dp.norm();
    r.angle_error_rad = std::abs(dr.angle());
    if (r.position_error_m < 1e-6 && r.angle_error_rad < 1e-6) {
      r.converged = true;
      break;
    }
    Eigen::Matrix<double, 6, 1> err;
    err << dp, dr.angle() * dr.axis();
    const Eigen::MatrixXd jac = link_jacobian(robot, poses, link, tip_in_link.translation());
    const Eigen::MatrixXd jjt = jac * jac.transpose() + kDamping * Eigen::MatrixXd::Identity(6, 6);
    const Eigen::MatrixXd pinv = jac.transpose() * jjt.ldlt().solve(Eigen::MatrixXd::Identity(6, 6));
    const Eigen::MatrixXd null = Eigen::MatrixXd::Identity(n, n) - pinv * jac;
    Eigen::VectorXd step = pinv * err + null * (kRestGain * (rest_q - r.q));
    const double largest = step.cwiseAbs().maxCoeff();
    if (largest > 0.2) step *= 0.2 / largest;
    r.q += step;
    for (int i = 0; i < n; ++i) {
      const Joint& j = robot.joints[static_cast<std::size_t>(robot.movable[static_cast<std::size_t>(i)])];
      r.q[i] = std::clamp(r.q[i], j.lower, j.upper);
    }
  }
  return r;
}

}  // namespace tactus::robot
