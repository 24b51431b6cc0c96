// Joints of the arm (scenes with [robot]): per movable joint its angle between its limits and the
// applied torque against its effort limit. The numbers come from app/joint_table (tested there).
#include <imgui.h>

#include <cstdio>

#include "app/joint_table.hpp"
#include "app/panels/panel.hpp"
#include "app/studio.hpp"

namespace tactus::app {

namespace {

// A horizontal bar with a marker at `fraction` (0 .. 1) and the limits' ends as ticks.
void limit_bar(float width, double fraction, bool near_limit) {
  const ImVec2 p = ImGui::GetCursorScreenPos();
  const float h = ImGui::GetFrameHeight() * 0.6f;
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const float y = p.y + 0.5f * (ImGui::GetFrameHeight() - h);
  dl->AddRectFilled(ImVec2(p.x, y), ImVec2(p.x + width, y + h), ImGui::GetColorU32(ImGuiCol_FrameBg));
  const float x = p.x + static_cast<float>(fraction) * width;
  const ImU32 marker = near_limit ? IM_COL32(255, 90, 70, 255) : IM_COL32(240, 150, 50, 255);
  dl->AddRectFilled(ImVec2(x - 2.0f, y - 2.0f), ImVec2(x + 2.0f, y + h + 2.0f), marker);
  dl->AddLine(ImVec2(p.x + 0.5f * width, y), ImVec2(p.x + 0.5f * width, y + h), IM_COL32(150, 150, 160, 160));
  ImGui::Dummy(ImVec2(width, ImGui::GetFrameHeight()));
}

class JointPanel final : public Panel {
 public:
  const char* title() const override { return "Arm joints"; }
  bool visible(const Studio& studio) const override { return studio.session().arm() != nullptr; }

  void draw(PanelContext& ctx) override {
    const robot::ArmSim* arm = ctx.studio.session().arm();
    if (arm == nullptr) return;
    const std::vector<JointRow> rows = joint_rows(*arm);
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    ImGui::TextWrapped("%s: angle and limits (deg); bar: the angle between the limits; torque / effort (N m)",
                       arm->model().name.c_str());
    ImGui::PopStyleColor();
    const float w = ImGui::GetContentRegionAvail().x;
    const float half = (w - ImGui::GetStyle().ItemSpacing.x) / 2.0f;
    for (const JointRow& r : rows) {
      ImGui::PushID(r.name.c_str());
      if (r.limited) {
        ImGui::Text("%-4s %+7.1f   [%.0f, %.0f]", r.name.c_str(), r.angle_deg, r.lower_deg, r.upper_deg);
      } else {
        ImGui::Text("%-4s %+7.1f   (continuous)", r.name.c_str(), r.angle_deg);
      }
      if (r.limited) {
        limit_bar(half, r.limit_fraction, r.near_limit);
        if (ImGui::IsItemHovered()) {
          ImGui::SetTooltip("%.1f deg from the lower limit, %.1f deg from the upper", r.angle_deg - r.lower_deg,
                            r.upper_deg - r.angle_deg);
        }
      } else {
        ImGui::Dummy(ImVec2(half, ImGui::GetFrameHeight()));
      }
      ImGui::SameLine();
      char torque[48];
      if (r.effort_nm > 0.0) {
        std::snprintf(torque, sizeof torque, "%+.1f / %.0f", r.torque_nm, r.effort_nm);
      } else {
        std::snprintf(torque, sizeof torque, "%+.1f N m", r.torque_nm);
      }
      ImGui::ProgressBar(static_cast<float>(r.effort_fraction), ImVec2(half, 0), torque);
      ImGui::PopID();
    }
  }
};

}  // namespace

std::unique_ptr<Panel> make_joint_panel() { return std::make_unique<JointPanel>(); }

}  // namespace tactus::app
