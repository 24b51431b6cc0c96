// Localization: grasp a tool at a random or chosen in-hand pose, estimate the pose with voting,
// ICP or PHOR (a model fit in the background from grasps collected in the background, or loaded
// from a `tactus-headless localize fit` file) and show estimate, second mode and truth over the
// heat maps.
#include <imgui.h>

#include "algorithms/common/angles.hpp"
#include "app/panels/panel.hpp"
#include "app/studio.hpp"
#include "engine/scene/object_model.hpp"

namespace tactus::app {

namespace {

namespace loc = localization;

class LocalizationPanel final : public Panel {
 public:
  const char* title() const override { return "Localization"; }
  bool open_by_default() const override { return false; }

  void draw(PanelContext& ctx) override {
    Studio& s = ctx.studio;
    LocalizationController& L = s.localization();
    LocalizationSettings& st = L.settings;
    const float w = ImGui::GetContentRegionAvail().x;
    if (objects_.empty()) objects_ = scene::object_names();
    const bool busy = L.fitting() || L.grasping();
    ImGui::BeginDisabled(busy);
    ImGui::SetNextItemWidth(w * 0.55f);
    if (ImGui::BeginCombo("object", st.object.c_str())) {
      for (const auto& o : objects_) {
        if (ImGui::Selectable(o.c_str(), st.object == o)) st.object = o;
      }
      ImGui::EndCombo();
    }
    ImGui::SetNextItemWidth(w * 0.55f);
    if (ImGui::BeginCombo("method", loc::method_name(st.method).c_str())) {
      for (auto m : {loc::Method::kVoting, loc::Method::kIcp, loc::Method::kPhor}) {
        if (ImGui::Selectable(loc::method_name(m).c_str(), st.method == m)) st.method = m;
      }
      ImGui::EndCombo();
    }
    ImGui::EndDisabled();

    // The model.
    if (const auto m = L.model(st.method)) {
      ImGui::Text("model: %s, %d grasps", loc::method_name(st.method).c_str(), m->trained_on_grasps);
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("trained on %s", m->trained_on_file.c_str());
    } else {
      ImGui::TextDisabled("no %s model for %s yet", loc::method_name(st.method).c_str(), st.object.c_str());
    }
    ImGui::BeginDisabled(busy);
    ImGui::SetNextItemWidth(w * 0.35f);
    ImGui::SliderInt("grasps", &st.training_grasps, 5, 100);
    ImGui::SameLine();
    if (ImGui::Button("Collect & fit")) L.fit();
    ImGui::SetNextItemWidth(w - 50.0f);
    ImGui::InputText("##model", path_, sizeof path_);
    ImGui::SameLine();
    if (ImGui::Button("Load")) {
      try {
        L.load_model(path_);
      } catch (const std::exception& e) {
        s.set_message(e.what());
      }
    }
    ImGui::EndDisabled();
    if (L.fitting() && L.fit_progress() != nullptr) {
      ImGui::ProgressBar(static_cast<float>(L.fit_progress()->fraction()), ImVec2(w, 0), L.fit_progress()->stage().c_str());
    }

    // The grasp.
    ImGui::Separator();
    ImGui::BeginDisabled(busy);
    if (ImGui::Button("Random grasp")) L.grasp_random();
    ImGui::SameLine();
    if (ImGui::Button("Grasp at")) L.grasp_at(pose_);
    ImGui::SameLine();
    ImGui::BeginDisabled(!L.shown() || !L.has_model());
    if (ImGui::Button("Estimate again")) L.estimate_again();
    ImGui::EndDisabled();
    ImGui::SetNextItemWidth(w * 0.62f);
    float p[3] = {static_cast<float>(pose_.x_cm), static_cast<float>(pose_.y_cm), static_cast<float>(pose_.angle_deg)};
    if (ImGui::DragFloat3("x y cm, deg", p, 0.1f)) pose_ = {p[0], p[1], p[2]};
    ImGui::EndDisabled();
    if (L.grasping()) ImGui::TextDisabled("grasping and localizing ...");
    if (!L.error().empty()) {
      ImGui::PushTextWrapPos(0.0f);
      ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.3f, 1.0f), "%s", L.error().c_str());
      ImGui::PopTextWrapPos();
    }
    if (const auto& sh = L.shown()) {
      ImGui::Checkbox("show over the heat maps", &s.view().show_localization);
      ImGui::TextColored(ImVec4(0.3f, 1.0f, 0.3f, 1.0f), "truth     %+6.2f %+6.2f cm %+7.1f deg", sh->truth.x_cm, sh->truth.y_cm, sh->truth.angle_deg);
      if (sh->estimate && sh->estimate->valid) {
        const auto& e = *sh->estimate;
        ImGui::TextColored(ImVec4(1.0f, 0.25f, 0.8f, 1.0f), "estimate  %+6.2f %+6.2f cm %+7.1f deg", 100 * e.pose.x, 100 * e.pose.y,
                           rad_to_deg(e.pose.theta));
        if (e.modes.size() > 1) {
          ImGui::TextColored(ImVec4(1.0f, 0.67f, 0.25f, 1.0f), "2nd mode  %+6.2f %+6.2f cm %+7.1f deg", 100 * e.modes[1].pose.x,
                             100 * e.modes[1].pose.y, rad_to_deg(e.modes[1].pose.theta));
        }
        ImGui::TextWrapped("error %.2f cm, %.1f deg (%s, %d observations)", sh->position_error_cm, sh->angle_error_deg,
                    loc::method_name(sh->method).c_str(), e.observation_count);
      } else if (sh->estimate) {
        ImGui::TextDisabled("no observation above the threshold: nothing to localize");
      } else {
        ImGui::TextDisabled("no model: fit or load one to estimate");
      }
    }
  }

 private:
  std::vector<std::string> objects_;
  scene::InHandPose pose_{0.0, 0.0, 90.0};
  char path_[512] = "model.json";
};

}  // namespace

std::unique_ptr<Panel> make_localization_panel() { return std::make_unique<LocalizationPanel>(); }

}  // namespace tactus::app
