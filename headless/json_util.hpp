#pragma once
// JSON forms of engine state shared by several commands.
#include "headless/cli.hpp"

#include "engine/scene/scene_spec.hpp"
#include "engine/tasks/learning.hpp"
#include "engine/world/world.hpp"

namespace tactus::cli {

Json pose_json(const Eigen::Isometry3d& pose);    // {position_m, rpy_deg}
Json body_poses_json(const world::World& world);  // dynamic bodies by name
Json in_hand_json(const scene::InHandPose& pose); // {x_cm, y_cm, angle_deg}

}  // namespace tactus::cli
