#include "app/ui.hpp"

#include <imgui.h>

#include <algorithm>
#include <optional>

#include "app/frame_timer.hpp"
#include "app/shortcuts.hpp"
#include "app/studio.hpp"

namespace tactus::app {

UiLayout compute_layout(int width, int height) {
  UiLayout l;
  const float w = static_cast<float>(width);
  const float panels = std::min(l.left_width + l.right_width, w * 2.0f / 3.0f);
  const float k = panels / (l.left_width + l.right_width);
  l.left_width *= k;
  l.right_width *= k;
  l.viewport.x = static_cast<int>(l.left_width);
  l.viewport.y = 0;
  l.viewport.width = std::max(1, width - static_cast<int>(l.left_width) - static_cast<int>(l.right_width));
  l.viewport.height = std::max(1, height);
  return l;
}

StudioUi::StudioUi() {
  left_.push_back(make_simulation_panel());
  left_.push_back(make_gripper_panel());
  left_.push_back(make_joint_panel());
  left_.push_back(make_recording_panel());
  left_.push_back(make_learning_panel());
  left_.push_back(make_localization_panel());
  right_.push_back(make_tactile_panel());
}

StudioUi::~StudioUi() = default;

void setup_imgui_style() {
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // fixed layout, nothing to remember
  ImGui::StyleColorsDark();
  ImGuiStyle& st = ImGui::GetStyle();
  st.WindowRounding = 0.0f;
  st.FrameRounding = 3.0f;
  st.WindowPadding = ImVec2(8, 6);
  st.ItemSpacing = ImVec2(6, 4);
  st.WindowBorderSize = 0.0f;
  st.Colors[ImGuiCol_WindowBg].w = 1.0f;  // the columns' background is a glClear of this colour
  // Fewer, cheaper triangles: llvmpipe rasterizes on the CPU.
  st.AntiAliasedLines = false;
  st.AntiAliasedFill = false;
}

void StudioUi::draw(Studio& studio, const FrameTimer& timer, const UiLayout& layout) {
  PanelContext ctx{studio, timer};
  const ImGuiWindowFlags fixed = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                 ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoTitleBar |
                                 ImGuiWindowFlags_NoBringToFrontOnFocus | ImGuiWindowFlags_NoBackground;
  const float h = static_cast<float>(layout.viewport.height);
  auto column = [&](const char* name, float x, float w, std::vector<std::unique_ptr<Panel>>& panels) {
    ImGui::SetNextWindowPos(ImVec2(x, 0), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(w, h), ImGuiCond_Always);
    ImGui::Begin(name, nullptr, fixed);
    for (auto& p : panels) {
      if (!p->visible(studio)) continue;
      const ImGuiTreeNodeFlags flags = p->open_by_default() ? ImGuiTreeNodeFlags_DefaultOpen : 0;
      if (open_all_) ImGui::SetNextItemOpen(true);
      if (ImGui::CollapsingHeader(p->title(), flags)) {
        ImGui::PushID(p->title());
        p->draw(ctx);
        ImGui::PopID();
      }
    }
    ImGui::End();
  };
  column("##controls", 0.0f, layout.left_width, left_);
  column("##tactile", static_cast<float>(layout.viewport.x + layout.viewport.width), layout.right_width, right_);
  open_all_ = false;
  draw_overlay(studio, timer, layout);
  if (studio.view().show_help) draw_help(studio, layout);
}

// A replayed demonstration's hand path in the 3D view: the measured hand positions projected by
// the camera (grey), the commanded target at the shown frame (orange) and the hand there (blue).
static void draw_replay_path(Studio& studio, const render::Viewport& vp) {
  RecordingController& rec = studio.recording();
  const Replay* r = rec.replay();
  if (r == nullptr) return;
  ImDrawList* dl = ImGui::GetBackgroundDrawList();
  const render::OrbitCamera& cam = studio.camera();
  std::optional<Eigen::Vector2d> prev;
  for (const auto& f : r->recording.frames) {
    const auto px = cam.project(vp, f.hand.translation());
    if (px && prev) dl->AddLine(ImVec2(float(prev->x()), float(prev->y())), ImVec2(float(px->x()), float(px->y())), IM_COL32(60, 60, 70, 220), 2.0f);
    prev = px;
  }
  const auto& shown = r->recording.frames[static_cast<std::size_t>(std::max(0, r->frame_index()))];
  if (const auto t = cam.project(vp, shown.target.translation())) dl->AddCircleFilled(ImVec2(float(t->x()), float(t->y())), 5.0f, IM_COL32(255, 150, 40, 255));
  if (const auto h = cam.project(vp, shown.hand.translation())) dl->AddCircleFilled(ImVec2(float(h->x()), float(h->y())), 6.0f, IM_COL32(60, 140, 255, 255));
}

void StudioUi::draw_overlay(Studio& studio, const FrameTimer& timer, const UiLayout& layout) {
  const render::Viewport& vp = layout.viewport;
  draw_replay_path(studio, vp);
  ImGui::SetNextWindowPos(ImVec2(static_cast<float>(vp.x) + 8, 8), ImGuiCond_Always);
  ImGui::SetNextWindowBgAlpha(0.55f);
  ImGui::Begin("##status", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoInputs |
                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav);
  SimSession& sim = studio.session();
  ImGui::Text("%s   t %.2f s   %s %.3gx   %.0f fps", sim.spec().name.c_str(), sim.world().time_s(),
              sim.running() ? "running" : "paused", sim.speed(), timer.fps());
  if (sim.last_advance().budget_hit || sim.last_advance().dropped_s > 0) {
    ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.3f, 1.0f), "simulation behind real time");
  }
  if (studio.teach().dragging()) {
    ImGui::TextColored(ImVec4(1.0f, 0.7f, 0.3f, 1.0f), "teaching: %s", drag_mode_name(studio.teach().mode()));
  } else if (studio.viewport().hovered() != nullptr) {
    ImGui::TextUnformatted("press and drag to move the gripper (Shift: depth, Ctrl: turn)");
  } else {
    ImGui::TextDisabled("F1: help");
  }
  if (studio.recording().state() == TakeState::kRecording) {
    ImGui::TextColored(ImVec4(1.0f, 0.3f, 0.3f, 1.0f), "REC %.1f s  (F5 stops)", studio.recording().timeline().duration_s());
  }
  if (studio.skill_run().running()) {
    ImGui::TextColored(ImVec4(0.5f, 0.85f, 1.0f, 1.0f), "running skill: %s %.0f %%", studio.skill_run().label().c_str(),
                       100.0 * studio.skill_run().progress());
  }
  if (!studio.message().empty()) ImGui::TextUnformatted(studio.message().c_str());
  ImGui::End();
}

void StudioUi::draw_help(Studio& studio, const UiLayout& layout) {
  const render::Viewport& vp = layout.viewport;
  ImGui::SetNextWindowPos(ImVec2(vp.x + 0.5f * vp.width, vp.y + 0.5f * vp.height), ImGuiCond_Always,
                          ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowBgAlpha(0.92f);
  bool open = true;
  ImGui::Begin("Help (F1)", &open, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse |
                                      ImGuiWindowFlags_NoSavedSettings);
  ImGui::TextUnformatted("Mouse in the 3D view");
  ImGui::Separator();
  if (ImGui::BeginTable("mouse", 2)) {
    for (const auto& m : mouse_controls()) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(m.gesture.c_str());
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(m.action.c_str());
    }
    ImGui::EndTable();
  }
  ImGui::Spacing();
  ImGui::TextUnformatted("Keys");
  ImGui::Separator();
  if (ImGui::BeginTable("keys", 2)) {
    for (const auto& s : shortcuts()) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(s.keys.c_str());
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(s.action.c_str());
    }
    ImGui::EndTable();
  }
  ImGui::Spacing();
  ImGui::TextDisabled("The drag moves the impedance target; the hand follows physically and presses\n"
                      "no harder than the gripper panel's press limit. Letting go leaves the hand where it is.");
  ImGui::End();
  if (!open) studio.view().show_help = false;
}

}  // namespace tactus::app
