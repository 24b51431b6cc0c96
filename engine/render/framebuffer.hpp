#pragma once
// An offscreen render target (colour + depth/stencil renderbuffers, optionally multisampled and
// resolved), and pixel read-back into OpenCV images. Needs a current GL 3.3 context.
#include <opencv2/core.hpp>

namespace tactus::render {

class Framebuffer {
 public:
  // Throws std::runtime_error when the framebuffer is incomplete or the size is not positive.
  Framebuffer(int width, int height, int samples = 4);
  ~Framebuffer();
  Framebuffer(const Framebuffer&) = delete;
  Framebuffer& operator=(const Framebuffer&) = delete;

  void bind();  // the target of the following draws
  // Resolves the samples and returns the image as 8-bit BGR (OpenCV's order), top row first.
  [[nodiscard]] cv::Mat read_bgr();

  [[nodiscard]] int width() const { return width_; }
  [[nodiscard]] int height() const { return height_; }
  [[nodiscard]] int samples() const { return samples_; }

 private:
  int width_, height_, samples_;
  unsigned draw_fbo_ = 0, color_rb_ = 0, depth_rb_ = 0;
  unsigned resolve_fbo_ = 0, resolve_rb_ = 0;
};

// Reads the colour buffer of the currently bound read framebuffer (e.g. the window's back buffer)
// as 8-bit BGR, top row first.
cv::Mat read_pixels_bgr(int width, int height);

}  // namespace tactus::render
