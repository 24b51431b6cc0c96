#pragma once
// The view the studio opens with and `tactus-headless render` draws by default: the gripper and
// the surface below it, seen from the front-left and a little above, so both jaws, the gap
// between them and the held tool are visible. With an arm carrying the gripper, the same direction
// but aimed at and far enough for the whole arm and the surface below the hand. No OpenGL.
#include "engine/render/camera.hpp"
#include "engine/robot/arm_sim.hpp"
#include "engine/world/world.hpp"

namespace tactus::render {

OrbitCamera default_view(const world::World& world, const robot::ArmSim* arm = nullptr);

}  // namespace tactus::render
