#pragma once
// An OpenGL 3.3 core context without any window or X server (EGL surfaceless, Mesa llvmpipe),
// for headless rendering. GLFW 3.3 cannot create windowless contexts, hence EGL directly.
#include <string>

namespace tactus::render {

class EglContext {
 public:
  EglContext();  // throws std::runtime_error with EGL's reason when no context can be made
  ~EglContext();
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

  void make_current();
  [[nodiscard]] std::string renderer() const;  // GL_RENDERER, GL_VERSION

 private:
  void* display_ = nullptr;
  void* context_ = nullptr;
};

}  // namespace tactus::render
