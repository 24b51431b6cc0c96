#pragma once
// The studio's main loop: window, ImGui, renderer and Studio together.
#include <chrono>

#include "app/app_options.hpp"

namespace tactus::app {

// Returns the exit status: 0, 1 (no display / GL failure), 2 (bad input: scene, script, option).
int run_app(const AppOptions& options, std::chrono::steady_clock::time_point launched);

}  // namespace tactus::app
