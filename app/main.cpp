// tactus: the desktop teaching studio (GLFW + Dear ImGui + OpenGL 3.3). See docs/studio.md.
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "algorithms/common/error.hpp"
#include "app/app_main.hpp"
#include "app/app_options.hpp"

int main(int argc, char** argv) {
  const auto launched = std::chrono::steady_clock::now();
  tactus::app::AppOptions options;
  try {
    options = tactus::app::parse_app_options(std::vector<std::string>(argv + 1, argv + argc));
  } catch (const tactus::InputError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
  if (options.help) {
    std::fputs(tactus::app::app_usage().c_str(), stdout);
    return 0;
  }
  return tactus::app::run_app(options, launched);
}
