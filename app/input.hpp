#pragma once
// Input of one UI frame in plain terms, from GLFW or from an input script. No GUI code.
#include <Eigen/Core>
#include <string>
#include <vector>

namespace tactus::app {

enum class Key {
  kSpace, kPeriod, kR, kV, kHome, kO, kC, kG, kEqual, kMinus, kLeftBracket, kRightBracket, k1, kT,
  kF1, kF12, kP, kEscape, kQ, kF5, kS, kDelete, kUnknown
};

struct Modifiers {
  bool shift = false;
  bool ctrl = false;
  bool alt = false;
  bool operator==(const Modifiers&) const = default;
};

struct KeyPress {
  Key key = Key::kUnknown;
  Modifiers mods;
};

struct PointerState {
  Eigen::Vector2d position_px{-1.0, -1.0};  // window pixels, origin top-left, y down
  bool left = false, right = false, middle = false;
  double wheel = 0.0;  // steps this frame, positive = away from the user (zoom in)
  Modifiers mods;
};

// Key names as input scripts and the help overlay spell them ("space", "f1", "equal", ...).
const char* key_name(Key key);
Key key_from_name(const std::string& name);  // kUnknown when not a name

}  // namespace tactus::app
