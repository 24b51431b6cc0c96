#include "engine/render/offscreen_renderer.hpp"

#include "engine/render/framebuffer.hpp"
#include "engine/render/gl.hpp"

namespace tactus::render {

OffscreenRenderer::OffscreenRenderer() : renderer_(std::make_unique<SceneRenderer>()) {}

OffscreenRenderer::~OffscreenRenderer() {
  context_.make_current();
  framebuffer_.reset();
  renderer_.reset();
}

cv::Mat OffscreenRenderer::render(const world::World& world, const OrbitCamera& camera, int width, int height,
                                  const RenderOptions& options, const sensors::TactileFrame* frame, int samples,
                                  const robot::ArmSim* arm) {
  context_.make_current();
  if (!framebuffer_ || framebuffer_->width() != width || framebuffer_->height() != height ||
      samples != samples_requested_) {
    framebuffer_.reset();
    framebuffer_ = std::make_unique<Framebuffer>(width, height, samples);
    samples_requested_ = samples;
  }
  framebuffer_->bind();
  renderer_->draw(world, camera, Viewport{0, 0, width, height}, height, options, frame, arm);
  glFinish();
  return framebuffer_->read_bgr();
}

}  // namespace tactus::render
