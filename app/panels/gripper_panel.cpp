// Gripper: jaws, grip force, the hand's state and the teaching drag's settings.
#include <imgui.h>

#include <algorithm>

#include "app/panels/panel.hpp"
#include "app/studio.hpp"

namespace tactus::app {

namespace {

class GripperPanel final : public Panel {
 public:
  const char* title() const override { return "Gripper"; }

  void draw(PanelContext& ctx) override {
    Studio& s = ctx.studio;
    TeachController& teach = s.teach();
    const world::Gripper& g = s.session().world().gripper();
    const float w = ImGui::GetContentRegionAvail().x;
    const float bw = (w - ImGui::GetStyle().ItemSpacing.x) / 2.0f;

    if (ImGui::Button("Open jaws (O)", ImVec2(bw, 0))) s.post(intent::OpenJaws{});
    ImGui::SameLine();
    if (ImGui::Button("Close jaws (C)", ImVec2(bw, 0))) s.post(intent::CloseJaws{});
    float open_cm = static_cast<float>(100.0 * teach.settings().open_opening_m);
    ImGui::SetNextItemWidth(w - 100);
    if (ImGui::SliderFloat("open to", &open_cm, 0.0f, 100.0f * static_cast<float>(g.params().max_opening_m), "%.1f cm")) {
      teach.settings().open_opening_m = 0.01 * open_cm;
      if (!g.closing()) s.post(intent::OpenJaws{});
    }
    float force = static_cast<float>(g.grip_force_n());
    ImGui::SetNextItemWidth(w - 100);
    if (ImGui::SliderFloat("grip force", &force, 0.5f, 60.0f, "%.1f N")) s.post(intent::SetGripForce{force});
    ImGui::Text("jaws %s, opening %.1f mm", g.closing() ? "closing" : "opening / open", 1000.0 * g.opening_m());

    ImGui::Separator();
    const Eigen::Isometry3d hand = g.hand_pose();
    const Eigen::Vector3d p = hand.translation();
    const double surface = s.session().world().surface_height_m(p.x(), p.y());
    ImGui::Text("hand %.1f, %.1f, %.1f cm", 100 * p.x(), 100 * p.y(), 100 * p.z());
    if (surface > 0) ImGui::Text("grasp centre %.1f cm above the surface", 100 * (p.z() - surface));
    const double lead = (g.target().translation() - p).norm();
    const double stiffness = s.session().hand_impedance().stiffness_n_per_m;
    ImGui::Text("target lead %.1f mm  (spring %.1f N)", 1000 * lead, lead * stiffness);

    ImGui::Separator();
    if (teach.dragging()) {
      ImGui::TextColored(ImVec4(1.0f, 0.7f, 0.3f, 1.0f), "dragging: %s", drag_mode_name(teach.mode()));
    } else {
      ImGui::TextDisabled("drag it: Shift = depth, Ctrl = turn");
    }
    float max_force = static_cast<float>(teach.settings().max_lead_m * stiffness);
    ImGui::SetNextItemWidth(w - 100);
    if (ImGui::SliderFloat("press limit", &max_force, 1.0f, 100.0f, "%.0f N") && stiffness > 0.0) {
      teach.settings().max_lead_m = std::max(1e-4, max_force / stiffness);
    }
    if (ImGui::IsItemHovered()) {
      ImGui::SetTooltip("the target stays within %.1f cm of the hand: at most this force when blocked",
                        100.0 * teach.settings().max_lead_m);
    }
    ImGui::Checkbox("keep pressing after release", &teach.settings().hold_target_on_release);
  }
};

}  // namespace

std::unique_ptr<Panel> make_gripper_panel() { return std::make_unique<GripperPanel>(); }

}  // namespace tactus::app
