#pragma once
// The studio window's ImGui layer: the fixed layout (controls on the left, tactile view on the
// right, the 3D viewport between them), the panels, the viewport's status overlay and the F1
// help. It reads the Studio and posts intents; it owns no model state.
#include <memory>
#include <vector>

#include "app/panels/panel.hpp"
#include "engine/render/camera.hpp"

namespace tactus::app {

class Studio;
class FrameTimer;

struct UiLayout {
  float left_width = 300.0f;
  float right_width = 380.0f;
  render::Viewport viewport;  // window pixels
};

// The layout for a window of `width` x `height` pixels (fits 1280 x 800; panels shrink on small
// windows so the viewport keeps at least a third of the width).
UiLayout compute_layout(int width, int height);

class StudioUi {
 public:
  StudioUi();
  ~StudioUi();
  // Call between ImGui::NewFrame() and ImGui::Render().
  void draw(Studio& studio, const FrameTimer& timer, const UiLayout& layout);
  // Opens every panel's header on the next frame (tests draw the panels that start closed).
  void open_all_panels() { open_all_ = true; }

 private:
  void draw_overlay(Studio& studio, const FrameTimer& timer, const UiLayout& layout);
  void draw_help(Studio& studio, const UiLayout& layout);

  std::vector<std::unique_ptr<Panel>> left_;
  std::vector<std::unique_ptr<Panel>> right_;
  bool open_all_ = false;
};

// ImGui style and settings of the studio (no .ini file: the layout is fixed).
void setup_imgui_style();

}  // namespace tactus::app
