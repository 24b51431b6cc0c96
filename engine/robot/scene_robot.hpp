#pragma once
// The robot a scene names ([robot], engine/scene/scene_spec.hpp), attached to a World built from
// that scene: the one call a front end or task makes after constructing the World. Scenes without
// [robot] get nullptr (the gripper floats, as before).
#include <memory>

#include "engine/robot/arm_sim.hpp"

namespace tactus::robot {

std::unique_ptr<ArmSim> attach_scene_robot(world::World& world);

}  // namespace tactus::robot
