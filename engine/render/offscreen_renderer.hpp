#pragma once
// Headless rendering: an EGL surfaceless GL 3.3 context, the scene renderer and a framebuffer
// object, together. Used by `tactus-headless render` and the render tests; no display needed.
#include <memory>
#include <opencv2/core.hpp>
#include <string>

#include "engine/render/egl_context.hpp"
#include "engine/render/scene_renderer.hpp"

namespace tactus::render {

class Framebuffer;

class OffscreenRenderer {
 public:
  OffscreenRenderer();  // throws std::runtime_error when no EGL context can be made
  ~OffscreenRenderer();

  // The world seen through `camera` as a width x height BGR image. Deterministic: the same world
  // state, camera and size give the same pixels. `arm`: as SceneRenderer::draw.
  cv::Mat render(const world::World& world, const OrbitCamera& camera, int width, int height,
                 const RenderOptions& options = {}, const sensors::TactileFrame* frame = nullptr,
                 int samples = 4, const robot::ArmSim* arm = nullptr);

  [[nodiscard]] std::string gl_renderer() const { return context_.renderer(); }
  [[nodiscard]] SceneRenderer& scene_renderer() { return *renderer_; }

 private:
  EglContext context_;
  std::unique_ptr<SceneRenderer> renderer_;
  std::unique_ptr<Framebuffer> framebuffer_;
  int samples_requested_ = -1;
};

}  // namespace tactus::render
