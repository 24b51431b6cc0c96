#pragma once
// Studio options for tests: a clock that never advances, so the physics never runs out of its
// frame budget and every run of a test steps the same number of times (deterministic).
#include <string>

#include "app/studio.hpp"

namespace tactus::app {

inline StudioOptions deterministic_options(const std::string& scene) {
  StudioOptions o;
  o.scene = scene;
  o.clock = [] { return 0.0; };
  return o;
}

}  // namespace tactus::app
