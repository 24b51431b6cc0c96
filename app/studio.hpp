#pragma once
// The studio without its window: the simulation session, the camera, the teaching and viewport
// controllers, the live tactile monitor and the view settings, driven by one FrameInput per UI
// frame and by intents. The ImGui layer (ui.cpp, panels/) only draws this state and posts
// intents; tests drive a Studio directly. No GUI code.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/input.hpp"
#include "app/learning_controller.hpp"
#include "app/localization_controller.hpp"
#include "app/recording_controller.hpp"
#include "app/skill_run_controller.hpp"
#include "app/intents.hpp"
#include "app/sim_session.hpp"
#include "app/tactile_monitor.hpp"
#include "app/teach_controller.hpp"
#include "app/viewport_controller.hpp"
#include "engine/render/camera.hpp"
#include "engine/render/scene_renderer.hpp"

namespace tactus::app {

struct StudioOptions {
  std::string scene = "scrape";
  std::uint64_t seed = 0;
  SessionSettings session;
  TeachSettings teach;
  RecordingSettings recording;
  SimSession::Clock clock;  // default: steady clock
};

struct ViewSettings {
  bool tint_pads = true;
  double tint_max_kpa = 20.0;  // heat maps and 3D tint share the scale
  bool auto_scale = true;      // scale top: TactileMonitor::auto_scale_kpa (a normal grip fills it, any sensor)
  bool shadows = true;
  bool grid = true;
  bool show_help = false;
  bool show_localization = true;  // the localization panel's poses over the heat maps
};

struct FrameInput {
  PointerState pointer;
  bool ui_has_mouse = false;     // the GUI owns the mouse (over a panel / widget active)
  bool ui_has_keyboard = false;  // a text field has focus: shortcuts off
  std::vector<KeyPress> keys;    // pressed this frame
  render::Viewport viewport;     // the 3D view's rectangle in window pixels
  double wall_dt_s = 0.0;        // since the previous frame
};

class Studio {
 public:
  explicit Studio(const StudioOptions& options);

  void post(Intent intent) { pending_.push_back(std::move(intent)); }
  void apply(const Intent& intent);
  // One UI frame: shortcuts -> intents, posted intents, mouse gestures, then real-time physics.
  void frame(const FrameInput& input);

  [[nodiscard]] SimSession& session() { return session_; }
  [[nodiscard]] const SimSession& session() const { return session_; }
  [[nodiscard]] TeachController& teach() { return teach_; }
  [[nodiscard]] ViewportController& viewport() { return viewport_; }
  [[nodiscard]] TactileMonitor& monitor() { return monitor_; }
  [[nodiscard]] RecordingController& recording() { return recording_; }
  [[nodiscard]] LearningController& learning() { return learning_; }
  [[nodiscard]] SkillRunController& skill_run() { return skill_run_; }
  [[nodiscard]] LocalizationController& localization() { return localization_; }
  // The tactile frame the heat maps and the pad tint show: the replayed one while a
  // demonstration is replayed, else the live one (nullptr before the first frame).
  [[nodiscard]] const sensors::TactileFrame* shown_frame() const;
  [[nodiscard]] render::OrbitCamera& camera() { return camera_; }
  [[nodiscard]] ViewSettings& view() { return view_; }
  [[nodiscard]] const render::Viewport& last_viewport() const { return last_viewport_; }
  [[nodiscard]] const std::vector<std::string>& scene_names() const { return scene_names_; }

  // Window pixel of a named scene point of the input scripts (gripper: palm centre, hand: grasp
  // centre, table: table centre) in the last frame's viewport; nullopt if unknown or off screen.
  [[nodiscard]] std::optional<Eigen::Vector2d> anchor_px(const std::string& name) const;

  [[nodiscard]] double scale_max_kpa() const;  // the colour scale in use
  [[nodiscard]] render::RenderOptions render_options() const;

  // Screenshot paths requested this frame ("" = choose a name); the window layer takes them.
  std::vector<std::string> take_screenshot_requests();
  [[nodiscard]] bool quit_requested() const { return quit_; }
  void set_message(std::string m) { message_ = std::move(m); }
  [[nodiscard]] const std::string& message() const { return message_; }
  [[nodiscard]] long long frames() const { return frames_; }

 private:
  SimSession session_;
  TeachController teach_;
  ViewportController viewport_;
  TactileMonitor monitor_;
  RecordingController recording_;
  LearningController learning_;
  SkillRunController skill_run_;
  LocalizationController localization_;
  render::OrbitCamera camera_;
  ViewSettings view_;
  std::vector<Intent> pending_;
  std::vector<std::string> screenshots_;
  std::vector<std::string> scene_names_;
  render::Viewport last_viewport_;
  std::string message_;
  std::string scene_shown_;
  bool quit_ = false;
  const tasks::Skill* skill_handed_over_ = nullptr;  // the last built skill given to the learning panel
  long long frames_ = 0;
};

}  // namespace tactus::app
