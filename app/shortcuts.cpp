#include "app/shortcuts.hpp"

namespace tactus::app {

namespace {
constexpr Modifiers kNone{};
constexpr Modifiers kShift{true, false, false};
constexpr Modifiers kCtrl{false, true, false};

// One call per row instead of one braced list: GCC 12 spent about 2.5 minutes at -O2 on the list
// (23 rows, each with two std::string temporaries and a std::variant, and a cleanup path per
// element), the costliest file of the whole build; row-by-row appends compile in about a second.
void add(std::vector<Shortcut>& table, Key key, Modifiers mods, const char* keys, const char* action,
         Intent intent) {
  table.push_back(Shortcut{key, mods, keys, action, std::move(intent)});
}

std::vector<Shortcut> make_shortcuts() {
  std::vector<Shortcut> table;
  table.reserve(23);
  add(table, Key::kSpace, kNone, "Space", "play / pause the simulation", intent::TogglePlay{});
  add(table, Key::kPeriod, kNone, ".", "single step: one tactile frame (20 ms)", intent::Step{20});
  add(table, Key::kPeriod, kShift, "Shift+.", "single step: one physics step (1 ms)", intent::Step{1});
  add(table, Key::kR, kCtrl, "Ctrl+R", "reset the scene", intent::ResetScene{});
  add(table, Key::kRightBracket, kNone, "]", "simulation twice as fast (up to 4x)", intent::ScaleSpeed{2.0});
  add(table, Key::kLeftBracket, kNone, "[", "simulation half as fast (down to 1/16x)", intent::ScaleSpeed{0.5});
  add(table, Key::k1, kNone, "1", "simulation in real time (1x)", intent::SetSpeed{1.0});
  add(table, Key::kO, kNone, "O", "open the jaws", intent::OpenJaws{});
  add(table, Key::kC, kNone, "C", "close the jaws with the grip force", intent::CloseJaws{});
  add(table, Key::kG, kNone, "G", "toggle the jaws (open / close)", intent::ToggleJaws{});
  add(table, Key::kEqual, kNone, "+ (=)", "grip force +1 N", intent::AdjustGripForce{1.0});
  add(table, Key::kMinus, kNone, "-", "grip force -1 N", intent::AdjustGripForce{-1.0});
  add(table, Key::kV, kNone, "V", "reset the view", intent::ResetView{});
  add(table, Key::kHome, kNone, "Home", "reset the view", intent::ResetView{});
  add(table, Key::kT, kNone, "T", "pads' cells tinted by pressure in the 3D view: on / off", intent::ToggleTint{});
  add(table, Key::kF5, kNone, "F5", "record a demonstration / stop the recording", intent::ToggleRecording{});
  add(table, Key::kS, kCtrl, "Ctrl+S", "save the recorded take as a demonstration", intent::SaveTake{});
  add(table, Key::kDelete, kCtrl, "Ctrl+Delete", "discard the recorded take", intent::DiscardTake{});
  add(table, Key::kF12, kNone, "F12", "screenshot of the window to PNG", intent::Screenshot{});
  add(table, Key::kP, kCtrl, "Ctrl+P", "screenshot of the window to PNG", intent::Screenshot{});
  add(table, Key::kF1, kNone, "F1", "this help", intent::ToggleHelp{});
  add(table, Key::kEscape, kNone, "Esc", "cancel a drag (the hand returns) / close the help", intent::CancelDrag{});
  add(table, Key::kQ, kCtrl, "Ctrl+Q", "quit", intent::Quit{});
  return table;
}
}  // namespace

const std::vector<Shortcut>& shortcuts() {
  static const std::vector<Shortcut> table = make_shortcuts();
  return table;
}

std::optional<Intent> intent_for(const KeyPress& press) {
  for (const auto& s : shortcuts()) {
    if (s.key == press.key && s.mods == press.mods) return s.intent;
  }
  return std::nullopt;
}

const std::vector<MouseControl>& mouse_controls() {
  static const std::vector<MouseControl> table = {
      {"Left-drag on the gripper", "teach: the hand follows the mouse in the plane facing you"},
      {"Shift + left-drag on the gripper", "teach: move the hand along the view axis (up = away)"},
      {"Ctrl + left-drag on the gripper", "teach: turn the hand about the vertical"},
      {"Left-drag elsewhere", "orbit the camera"},
      {"Right- or middle-drag, Shift + left-drag elsewhere", "pan the camera"},
      {"Wheel", "zoom"},
      {"Hover a heat-map cell", "pressure of that cell"},
  };
  return table;
}

}  // namespace tactus::app
