// The Tactus desktop studio (placeholder window until the teaching studio lands).
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "engine/scene/scene_spec.hpp"

int main(int argc, char** argv) {
  int max_frames = -1;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--frames" && i + 1 < argc) {
      max_frames = std::atoi(argv[++i]);
    } else if (a == "--help") {
      std::puts("usage: tactus [--frames N]\n  --frames N  quit after N frames (for tests)");
      return 0;
    } else {
      std::fprintf(stderr, "error: tactus: unknown option '%s' (allowed: --frames, --help)\n", a.c_str());
      return 2;
    }
  }
  if (glfwInit() != GLFW_TRUE) {
    std::fprintf(stderr,
                 "tactus: cannot open a window (no display?). The headless equivalent is tactus-headless,\n"
                 "e.g. tactus-headless simulate --scene scrape --seconds 2\n");
    return 1;
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  GLFWwindow* window = glfwCreateWindow(1280, 800, "Tactus", nullptr, nullptr);
  if (window == nullptr) {
    std::fprintf(stderr, "tactus: cannot create an OpenGL 3.3 window\n");
    glfwTerminate();
    return 1;
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(1);
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui_ImplGlfw_InitForOpenGL(window, true);
  ImGui_ImplOpenGL3_Init("#version 330 core");
  const auto scenes = tactus::scene::scene_names();
  for (int frame = 0; !glfwWindowShouldClose(window) && frame != max_frames; ++frame) {
    glfwPollEvents();
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    ImGui::Begin("Tactus");
    ImGui::TextUnformatted("Tactile manipulation studio");
    ImGui::Separator();
    ImGui::TextUnformatted("Scenes:");
    for (const auto& s : scenes) ImGui::BulletText("%s", s.c_str());
    ImGui::End();
    ImGui::Render();
    int w = 0, h = 0;
    glfwGetFramebufferSize(window, &w, &h);
    glViewport(0, 0, w, h);
    glClearColor(0.12f, 0.13f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    glfwSwapBuffers(window);
  }
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(window);
  glfwTerminate();
  return 0;
}
