#pragma once
// The studio's window: GLFW 3.3 with an OpenGL 3.3 core context, its input as PointerState and
// KeyPress values, and the ImGui GLFW/OpenGL3 backends attached to it.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "app/input.hpp"

struct GLFWwindow;

namespace tactus::app {

class GlfwWindow {
 public:
  // Throws std::runtime_error when no window can be opened (no display) or no GL 3.3 context.
  GlfwWindow(int width, int height, const std::string& title, int msaa, bool vsync);
  ~GlfwWindow();
  GlfwWindow(const GlfwWindow&) = delete;
  GlfwWindow& operator=(const GlfwWindow&) = delete;

  void poll_events();
  void swap_buffers();
  [[nodiscard]] bool should_close() const;

  [[nodiscard]] PointerState pointer();     // cursor, buttons, modifiers; wheel since the last call
  std::vector<KeyPress> take_key_presses();  // since the last call
  [[nodiscard]] Eigen::Vector2i window_size() const;
  [[nodiscard]] Eigen::Vector2i window_position() const;  // on the screen (root window)
  [[nodiscard]] Eigen::Vector2i framebuffer_size() const;
  [[nodiscard]] GLFWwindow* handle() const { return window_; }
  [[nodiscard]] std::string gl_renderer() const;

  // ImGui backends (GLFW + OpenGL3) on this window; call once after the ImGui context exists.
  void init_imgui();
  void shutdown_imgui();
  void imgui_new_frame();

 private:
  static void on_scroll(GLFWwindow* w, double dx, double dy);
  static void on_key(GLFWwindow* w, int key, int scancode, int action, int mods);

  GLFWwindow* window_ = nullptr;
  bool imgui_ = false;
  double wheel_ = 0.0;
  std::vector<KeyPress> keys_;
};

}  // namespace tactus::app
