#include "headless/json_util.hpp"

#include <cmath>

#include "algorithms/common/angles.hpp"

namespace tactus::cli {

Json pose_json(const Eigen::Isometry3d& pose) {
  const Eigen::Matrix3d r = pose.linear();
  // R = Rz(yaw) Ry(pitch) Rx(roll)
  const double pitch = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
  const double roll = std::atan2(r(2, 1), r(2, 2));
  const double yaw = std::atan2(r(1, 0), r(0, 0));
  const Eigen::Vector3d p = pose.translation();
  return {{"position_m", {p.x(), p.y(), p.z()}},
          {"rpy_deg", {rad_to_deg(roll), rad_to_deg(pitch), rad_to_deg(yaw)}}};
}

Json body_poses_json(const world::World& world) {
  Json bodies = Json::array();
  for (const auto& b : world.bodies()) {
    if (b->body->isStaticObject()) continue;
    Json j = pose_json(b->frame_pose());
    j["name"] = b->name;
    bodies.push_back(j);
  }
  return bodies;
}

Json in_hand_json(const scene::InHandPose& pose) {
  return {{"x_cm", pose.x_cm}, {"y_cm", pose.y_cm}, {"angle_deg", pose.angle_deg}};
}

}  // namespace tactus::cli
