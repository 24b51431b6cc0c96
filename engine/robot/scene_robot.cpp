#include "engine/robot/scene_robot.hpp"

#include "algorithms/common/angles.hpp"
#include "engine/robot/urdf_loader.hpp"
#include "engine/world/world.hpp"

namespace tactus::robot {

std::unique_ptr<ArmSim> attach_scene_robot(world::World& world) {
  const auto& spec = world.spec().robot;
  if (!spec) return nullptr;
  RobotModel model = load_urdf(spec->urdf);
  Eigen::VectorXd rest(static_cast<Eigen::Index>(spec->rest_deg.size()));
  for (std::size_t i = 0; i < spec->rest_deg.size(); ++i) rest[static_cast<Eigen::Index>(i)] = deg_to_rad(spec->rest_deg[i]);
  return std::make_unique<ArmSim>(world, std::move(model), spec->base_pose(), rest, spec->flange_link);
}

}  // namespace tactus::robot
