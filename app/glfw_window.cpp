#include "app/glfw_window.hpp"

#include "engine/render/gl.hpp"
// GLFW after the GL header, and without its own.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <stdexcept>

namespace tactus::app {

namespace {

Key map_key(int key) {
  switch (key) {
    case GLFW_KEY_SPACE: return Key::kSpace;
    case GLFW_KEY_PERIOD: return Key::kPeriod;
    case GLFW_KEY_KP_DECIMAL: return Key::kPeriod;
    case GLFW_KEY_R: return Key::kR;
    case GLFW_KEY_V: return Key::kV;
    case GLFW_KEY_HOME: return Key::kHome;
    case GLFW_KEY_O: return Key::kO;
    case GLFW_KEY_C: return Key::kC;
    case GLFW_KEY_G: return Key::kG;
    case GLFW_KEY_EQUAL: return Key::kEqual;
    case GLFW_KEY_KP_ADD: return Key::kEqual;
    case GLFW_KEY_MINUS: return Key::kMinus;
    case GLFW_KEY_KP_SUBTRACT: return Key::kMinus;
    case GLFW_KEY_LEFT_BRACKET: return Key::kLeftBracket;
    case GLFW_KEY_RIGHT_BRACKET: return Key::kRightBracket;
    case GLFW_KEY_1: return Key::k1;
    case GLFW_KEY_T: return Key::kT;
    case GLFW_KEY_F1: return Key::kF1;
    case GLFW_KEY_F12: return Key::kF12;
    case GLFW_KEY_P: return Key::kP;
    case GLFW_KEY_ESCAPE: return Key::kEscape;
    case GLFW_KEY_Q: return Key::kQ;
    case GLFW_KEY_F5: return Key::kF5;
    case GLFW_KEY_S: return Key::kS;
    case GLFW_KEY_DELETE: return Key::kDelete;
    default: return Key::kUnknown;
  }
}

std::string glfw_error() {
  const char* d = nullptr;
  glfwGetError(&d);
  return d != nullptr ? d : "unknown GLFW error";
}

}  // namespace

GlfwWindow::GlfwWindow(int width, int height, const std::string& title, int msaa, bool vsync) {
  if (glfwInit() != GLFW_TRUE) {
    throw std::runtime_error("cannot open a window: " + glfw_error() +
                             "\n(no display? the headless equivalent is tactus-headless, e.g. "
                             "tactus-headless render --scene scrape --out view.png)");
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_STENCIL_BITS, 8);
  glfwWindowHint(GLFW_DEPTH_BITS, 24);
  glfwWindowHint(GLFW_SAMPLES, msaa >= 2 ? msaa : 0);
  window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (window_ == nullptr && msaa >= 2) {  // no multisampled visual: try without
    glfwWindowHint(GLFW_SAMPLES, 0);
    window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  }
  if (window_ == nullptr) {
    const std::string e = glfw_error();
    glfwTerminate();
    throw std::runtime_error("cannot create an OpenGL 3.3 core window: " + e);
  }
  glfwSetWindowUserPointer(window_, this);
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(vsync ? 1 : 0);
  // Ours first: ImGui's backend chains to callbacks installed before it.
  glfwSetScrollCallback(window_, &GlfwWindow::on_scroll);
  glfwSetKeyCallback(window_, &GlfwWindow::on_key);
  if (msaa >= 2) glEnable(GL_MULTISAMPLE);
}

GlfwWindow::~GlfwWindow() {
  if (imgui_) shutdown_imgui();
  glfwDestroyWindow(window_);
  glfwTerminate();
}

void GlfwWindow::on_scroll(GLFWwindow* w, double /*dx*/, double dy) {
  static_cast<GlfwWindow*>(glfwGetWindowUserPointer(w))->wheel_ += dy;
}

void GlfwWindow::on_key(GLFWwindow* w, int key, int /*scancode*/, int action, int mods) {
  if (action != GLFW_PRESS && action != GLFW_REPEAT) return;
  const Key k = map_key(key);
  if (k == Key::kUnknown) return;
  Modifiers m;
  m.shift = (mods & GLFW_MOD_SHIFT) != 0;
  m.ctrl = (mods & GLFW_MOD_CONTROL) != 0;
  m.alt = (mods & GLFW_MOD_ALT) != 0;
  static_cast<GlfwWindow*>(glfwGetWindowUserPointer(w))->keys_.push_back({k, m});
}

void GlfwWindow::poll_events() { glfwPollEvents(); }
void GlfwWindow::swap_buffers() { glfwSwapBuffers(window_); }
bool GlfwWindow::should_close() const { return glfwWindowShouldClose(window_) != 0; }

PointerState GlfwWindow::pointer() {
  PointerState p;
  double x = 0, y = 0;
  glfwGetCursorPos(window_, &x, &y);
  p.position_px = {x, y};
  p.left = glfwGetMouseButton(window_, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
  p.right = glfwGetMouseButton(window_, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS;
  p.middle = glfwGetMouseButton(window_, GLFW_MOUSE_BUTTON_MIDDLE) == GLFW_PRESS;
  auto down = [this](int a, int b) { return glfwGetKey(window_, a) == GLFW_PRESS || glfwGetKey(window_, b) == GLFW_PRESS; };
  p.mods.shift = down(GLFW_KEY_LEFT_SHIFT, GLFW_KEY_RIGHT_SHIFT);
  p.mods.ctrl = down(GLFW_KEY_LEFT_CONTROL, GLFW_KEY_RIGHT_CONTROL);
  p.mods.alt = down(GLFW_KEY_LEFT_ALT, GLFW_KEY_RIGHT_ALT);
  p.wheel = wheel_;
  wheel_ = 0.0;
  return p;
}

std::vector<KeyPress> GlfwWindow::take_key_presses() {
  std::vector<KeyPress> out;
  out.swap(keys_);
  return out;
}

Eigen::Vector2i GlfwWindow::window_size() const {
  int w = 0, h = 0;
  glfwGetWindowSize(window_, &w, &h);
  return {w, h};
}

Eigen::Vector2i GlfwWindow::window_position() const {
  int x = 0, y = 0;
  glfwGetWindowPos(window_, &x, &y);
  return {x, y};
}

Eigen::Vector2i GlfwWindow::framebuffer_size() const {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  return {w, h};
}

std::string GlfwWindow::gl_renderer() const {
  const auto* r = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const auto* v = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  return std::string(r ? r : "?") + " / " + (v ? v : "?");
}

void GlfwWindow::init_imgui() {
  ImGui_ImplGlfw_InitForOpenGL(window_, true);
  ImGui_ImplOpenGL3_Init("#version 330 core");
  imgui_ = true;
}

void GlfwWindow::shutdown_imgui() {
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  imgui_ = false;
}

void GlfwWindow::imgui_new_frame() {
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
}

}  // namespace tactus::app
