#pragma once
// A panel of the studio window. Each panel is one file in app/panels/, draws the state of the
// Studio with ImGui and posts intents; it owns no model state (that lives in the GUI-free
// controllers of app/). A new panel is one more Panel listed in app/ui.cpp.
#include <memory>
#include <string>

namespace tactus::app {

class Studio;
class FrameTimer;

struct PanelContext {
  Studio& studio;
  const FrameTimer& timer;
};

class Panel {
 public:
  virtual ~Panel() = default;
  [[nodiscard]] virtual const char* title() const = 0;
  virtual void draw(PanelContext& ctx) = 0;
  [[nodiscard]] virtual bool open_by_default() const { return true; }
  // A panel of something the scene may lack (the arm's joints) hides itself.
  [[nodiscard]] virtual bool visible(const Studio& /*studio*/) const { return true; }
};

std::unique_ptr<Panel> make_simulation_panel();
std::unique_ptr<Panel> make_gripper_panel();
std::unique_ptr<Panel> make_joint_panel();
std::unique_ptr<Panel> make_tactile_panel();
std::unique_ptr<Panel> make_recording_panel();
std::unique_ptr<Panel> make_learning_panel();
std::unique_ptr<Panel> make_localization_panel();

}  // namespace tactus::app
