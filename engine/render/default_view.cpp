#include "engine/render/default_view.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace tactus::render {

namespace {
// The studio's 3D view is as narrow as 3 : 4 (600 x 800 of a 1280 x 800 window): the arm must fit
// that width too.
constexpr double kNarrowestAspect = 0.75;
constexpr double kArmMarginM = 0.15;  // beyond the link frames: the links' radii, the palm
}  // namespace

OrbitCamera default_view(const world::World& world, const robot::ArmSim* arm) {
  const Eigen::Vector3d hand = world.gripper().hand_pose().translation();
  const double surface = world.surface_height_m(hand.x(), hand.y());
  OrbitCamera c = OrbitCamera::framing(hand, surface);
  if (arm == nullptr) return c;
  Eigen::AlignedBox3d box(hand);
  if (std::isfinite(surface)) box.extend(Eigen::Vector3d(hand.x(), hand.y(), surface));
  for (const Eigen::Isometry3d& p : arm->link_world_poses()) box.extend(p.translation());
  const double radius = 0.5 * box.diagonal().norm() + kArmMarginM;
  const double half_fov = 0.5 * c.fov_y_deg * std::numbers::pi / 180.0;
  c.target = box.center();
  c.distance_m = std::max(c.distance_m, radius / std::sin(std::atan(kNarrowestAspect * std::tan(half_fov))));
  return c;
}

}  // namespace tactus::render
