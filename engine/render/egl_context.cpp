#include "engine/render/egl_context.hpp"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>

#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace tactus::render {

namespace {

std::string egl_error(const char* what) {
  return std::string("EGL: ") + what + " failed (error 0x" + [] {
    char buf[16];
    std::snprintf(buf, sizeof buf, "%04x", static_cast<unsigned>(eglGetError()));
    return std::string(buf);
  }() + ")";
}

}  // namespace

EglContext::EglContext() {
  auto get_platform_display =
      reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  EGLDisplay dpy = EGL_NO_DISPLAY;
  if (get_platform_display != nullptr) {
    dpy = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  }
  if (dpy == EGL_NO_DISPLAY) throw std::runtime_error("EGL: no surfaceless display (Mesa's EGL_MESA_platform_surfaceless is needed)");
  if (eglInitialize(dpy, nullptr, nullptr) != EGL_TRUE) throw std::runtime_error(egl_error("eglInitialize"));
  display_ = dpy;
  if (eglBindAPI(EGL_OPENGL_API) != EGL_TRUE) throw std::runtime_error(egl_error("eglBindAPI(OpenGL)"));
  // No surface is ever made (rendering goes to framebuffer objects), so any surface type will do;
  // the default (EGL_WINDOW_BIT) matches no surfaceless config.
  const EGLint config_attribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, 0, EGL_NONE};
  EGLConfig config = nullptr;
  EGLint count = 0;
  if (eglChooseConfig(dpy, config_attribs, &config, 1, &count) != EGL_TRUE || count < 1) {
    throw std::runtime_error(egl_error("eglChooseConfig"));
  }
  const EGLint ctx_attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                                EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
  context_ = eglCreateContext(dpy, config, EGL_NO_CONTEXT, ctx_attribs);
  if (context_ == EGL_NO_CONTEXT) throw std::runtime_error(egl_error("eglCreateContext(GL 3.3 core)"));
  make_current();
}

EglContext::~EglContext() {
  if (display_ != nullptr) {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (context_ != nullptr) eglDestroyContext(display_, context_);
    eglTerminate(display_);
  }
}

void EglContext::make_current() {
  if (eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_) != EGL_TRUE) {
    throw std::runtime_error(egl_error("eglMakeCurrent"));
  }
}

std::string EglContext::renderer() const {
  const auto* r = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const auto* v = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  return std::string(r ? r : "?") + " / " + (v ? v : "?");
}

}  // namespace tactus::render
