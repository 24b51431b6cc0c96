#pragma once
// What the person wants, in words of the model rather than of the mouse: the ImGui panels, the
// keyboard shortcuts and input scripts all turn input into these, and Studio::apply carries
// them out. Tests post intents directly, without a window.
#include <string>
#include <variant>

namespace tactus::app {

namespace intent {

// Simulation.
struct Play {};
struct Pause {};
struct TogglePlay {};
struct Step {  // advance while paused
  int physics_steps = 20;  // 20 = one tactile frame at 1 kHz / 50 Hz
};
struct ResetScene {};
struct LoadScene {
  std::string name_or_path;
};
struct SetSpeed {
  double factor = 1.0;  // simulated seconds per wall second
};
struct ScaleSpeed {
  double by = 2.0;
};

// Gripper.
struct OpenJaws {
  double opening_m = -1.0;  // < 0: the opening set in the gripper panel
};
struct CloseJaws {};
struct ToggleJaws {};
struct SetGripForce {
  double force_n = 15.0;
};
struct AdjustGripForce {
  double delta_n = 1.0;
};
struct CancelDrag {};

// Recording (the recording panel and F5 / Ctrl+S / Ctrl+Delete).
struct ToggleRecording {};
struct StopRecording {};
struct SaveTake {};
struct DiscardTake {};

// View and application.
struct ResetView {};
struct ToggleTint {};
struct ToggleHelp {};
struct Screenshot {
  std::string path;  // empty: a fresh name in the screenshot directory
};
struct Quit {};

}  // namespace intent

using Intent = std::variant<intent::Play, intent::Pause, intent::TogglePlay, intent::Step, intent::ResetScene,
                            intent::LoadScene, intent::SetSpeed, intent::ScaleSpeed, intent::OpenJaws,
                            intent::CloseJaws, intent::ToggleJaws, intent::SetGripForce, intent::AdjustGripForce,
                            intent::CancelDrag, intent::ResetView, intent::ToggleTint, intent::ToggleHelp,
                            intent::Screenshot, intent::Quit, intent::ToggleRecording, intent::StopRecording,
                            intent::SaveTake, intent::DiscardTake>;

}  // namespace tactus::app
