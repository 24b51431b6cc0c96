#pragma once
// The studio's keyboard shortcuts and mouse controls: one table that the key handling, the F1
// help overlay and docs/studio.md all follow. No GUI code.
#include <optional>
#include <string>
#include <vector>

#include "app/input.hpp"
#include "app/intents.hpp"

namespace tactus::app {

struct Shortcut {
  Key key;
  Modifiers mods;
  std::string keys;    // as shown to the person, e.g. "Shift+."
  std::string action;  // what it does
  Intent intent;
};

const std::vector<Shortcut>& shortcuts();

// The intent of a key press, if it is a shortcut (modifiers must match exactly).
std::optional<Intent> intent_for(const KeyPress& press);

struct MouseControl {
  std::string gesture;
  std::string action;
};
const std::vector<MouseControl>& mouse_controls();

}  // namespace tactus::app
