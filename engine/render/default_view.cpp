#include "engine/render/default_view.hpp"

namespace tactus::render {

OrbitCamera default_view(const world::World& world) {
  const Eigen::Vector3d hand = world.gripper().hand_pose().translation();
  return OrbitCamera::framing(hand, world.surface_height_m(hand.x(), hand.y()));
}

}  // namespace tactus::render
