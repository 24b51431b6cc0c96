#pragma once
// The view the studio opens with and `tactus-headless render` draws by default: the gripper and
// the surface below it, seen from the front-left and a little above, so both jaws, the gap
// between them and the held tool are visible. No OpenGL.
#include "engine/render/camera.hpp"
#include "engine/world/world.hpp"

namespace tactus::render {

OrbitCamera default_view(const world::World& world);

}  // namespace tactus::render
