#pragma once
// Draws a World with OpenGL 3.3 core: every body's parts as lit meshes (tessellated once per
// distinct geometry and cached on the GPU), a floor grid and a 10 cm grid on the table, planar
// shadows of the gripper and tools on the surface below the hand, the pads' cells tinted by
// pressure and the impedance target; and, given an arm (robot::ArmSim), its links' URDF visuals at
// their measured poses (the arm's bodies are not World bodies). The same class draws into the GLFW window of the studio and
// into the framebuffer object of headless rendering: it needs only a current GL 3.3 context.
#include <memory>

#include "engine/render/camera.hpp"
#include "engine/robot/arm_sim.hpp"
#include "engine/sensors/tactile_frame.hpp"
#include "engine/world/world.hpp"

namespace tactus::render {

struct RenderOptions {
  bool grid = true;
  bool shadows = true;
  bool tint_pads = true;       // colour the pads' cells by pressure (when a frame is given)
  double tint_max_kpa = 60.0;  // top of the colour scale
  bool show_target = true;     // the impedance target, when it is away from the hand (or `dragging`)
  bool dragging = false;       // the person is dragging the gripper: gripper drawn highlighted
  const world::SimBody* highlight = nullptr;  // the body under the mouse, drawn brighter
  Eigen::Vector3f background{0.78f, 0.82f, 0.87f};
};

struct RenderStats {
  int draw_calls = 0;
  long long triangles = 0;
};

class SceneRenderer {
 public:
  // A GL 3.3 core context must be current. Throws std::runtime_error when a shader fails.
  SceneRenderer();
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  // Draws into the currently bound framebuffer, inside `viewport` (pixels, origin top-left, y
  // down) of a framebuffer `framebuffer_height` pixels high. Clears only the viewport. `arm`, when
  // given, must be attached to `world`; its visuals are read on its model's first draw and kept.
  void draw(const world::World& world, const OrbitCamera& camera, const Viewport& viewport,
            int framebuffer_height, const RenderOptions& options,
            const sensors::TactileFrame* frame = nullptr, const robot::ArmSim* arm = nullptr);

  [[nodiscard]] std::size_t cached_meshes() const;
  [[nodiscard]] const RenderStats& last_stats() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tactus::render
