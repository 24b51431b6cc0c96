// Simulation: play / pause / step / reset, speed, scene chooser, view options.
#include <imgui.h>

#include <cmath>

#include "app/frame_timer.hpp"
#include "app/panels/panel.hpp"
#include "app/studio.hpp"

namespace tactus::app {

namespace {

class SimulationPanel final : public Panel {
 public:
  const char* title() const override { return "Simulation"; }

  void draw(PanelContext& ctx) override {
    Studio& s = ctx.studio;
    SimSession& sim = s.session();
    const float w = ImGui::GetContentRegionAvail().x;
    const float bw = (w - 2 * ImGui::GetStyle().ItemSpacing.x) / 3.0f;
    if (ImGui::Button(sim.running() ? "Pause" : "Play", ImVec2(bw, 0))) s.post(intent::TogglePlay{});
    ImGui::SameLine();
    if (ImGui::Button("Step", ImVec2(bw, 0))) s.post(intent::Step{20});
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("one tactile frame: 20 physics steps of 1 ms (key .)");
    ImGui::SameLine();
    if (ImGui::Button("Reset", ImVec2(bw, 0))) s.post(intent::ResetScene{});
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("rebuild the scene from its file and seed (Ctrl+R)");

    float log_speed = static_cast<float>(std::log2(sim.speed()));
    ImGui::SetNextItemWidth(w - 60);
    char label[32];
    std::snprintf(label, sizeof label, "%.3gx", sim.speed());
    if (ImGui::SliderFloat("speed", &log_speed, -4.0f, 2.0f, label)) {
      s.post(intent::SetSpeed{std::exp2(std::round(log_speed * 4.0f) / 4.0f)});
    }
    ImGui::Text("t = %.2f s   real-time factor %.2f", sim.world().time_s(), sim.real_time_factor());
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("simulated seconds per wall second over the last second");
    if (sim.frames_behind() > 0) {
      ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.3f, 1.0f), "behind: %lld frames, %.2f s lost", sim.frames_behind(),
                         sim.behind_s());
      if (ImGui::IsItemHovered()) {
        ImGui::SetTooltip("frames whose physics did not fit the frame budget, and the simulated time given up");
      }
    } else {
      ImGui::TextDisabled("keeping up with real time");
    }

    ImGui::Separator();
    const std::string current = sim.spec().name;
    ImGui::SetNextItemWidth(w - 60);
    if (ImGui::BeginCombo("scene", current.c_str())) {
      for (const auto& name : s.scene_names()) {
        if (ImGui::Selectable(name.c_str(), name == current)) s.post(intent::LoadScene{name});
      }
      ImGui::EndCombo();
    }
    if (sim.loading()) {
      const char spin[] = "|/-\\";
      ImGui::Text("loading %s %c", sim.loading_name().c_str(), spin[static_cast<int>(ImGui::GetTime() * 8) % 4]);
    } else if (!sim.load_error().empty()) {
      ImGui::PushTextWrapPos(0.0f);
      ImGui::TextColored(ImVec4(1.0f, 0.4f, 0.3f, 1.0f), "%s", sim.load_error().c_str());
      ImGui::PopTextWrapPos();
    } else {
      ImGui::PushTextWrapPos(0.0f);
      ImGui::TextDisabled("%s", sim.spec().description.c_str());
      ImGui::PopTextWrapPos();
    }

    ImGui::Separator();
    ViewSettings& v = s.view();
    if (ImGui::Button("Reset view")) s.post(intent::ResetView{});
    ImGui::SameLine();
    ImGui::Checkbox("shadows", &v.shadows);
    ImGui::SameLine();
    ImGui::Checkbox("grid", &v.grid);
    ImGui::Checkbox("pads tinted by pressure (T)", &v.tint_pads);
    ImGui::Text("%.0f fps, %.0f ms/frame (physics %.1f)", ctx.timer.fps(), 1000.0 * ctx.timer.last().frame_s,
                1000.0 * ctx.timer.last().physics_s);
    if (ImGui::IsItemHovered()) {
      ImGui::SetTooltip("ui %.1f ms, physics %.1f ms, drawing %.1f ms, swap %.1f ms", 1000.0 * ctx.timer.last().ui_s,
                        1000.0 * ctx.timer.last().physics_s, 1000.0 * ctx.timer.last().render_s,
                        1000.0 * ctx.timer.last().swap_s);
    }
  }
};

}  // namespace

std::unique_ptr<Panel> make_simulation_panel() { return std::make_unique<SimulationPanel>(); }

}  // namespace tactus::app
