// Learning: REPS on the skill's feedback weights in the background (scene variant, start / stop,
// mean reward with standard-error bars per update, episode counter, the current weights per
// phase), and running the learned or the zero-feedback skill in the viewport for comparison.
#include <imgui.h>

#include <cstdio>
#include <cstring>

#include "algorithms/common/error.hpp"
#include "app/panels/panel.hpp"
#include "app/panels/plot.hpp"
#include "app/studio.hpp"

namespace tactus::app {

namespace {

const char* const kVariants[] = {"scrape-elevated", "scrape-ramp", "scrape"};

class LearningPanel final : public Panel {
 public:
  const char* title() const override { return "Learning"; }
  bool open_by_default() const override { return false; }

  void draw(PanelContext& ctx) override {
    Studio& s = ctx.studio;
    LearningController& L = s.learning();
    const float w = ImGui::GetContentRegionAvail().x;
    draw_skill_source(s, L, w);
    if (!L.skill()) return;
    const bool busy = L.state() == LearningState::kRunning || L.state() == LearningState::kStopping;
    LearningSettings& st = L.settings;
    ImGui::BeginDisabled(busy);
    ImGui::SetNextItemWidth(w * 0.55f);
    if (ImGui::BeginCombo("scene", st.scene.c_str())) {
      for (const char* v : kVariants) {
        if (ImGui::Selectable(v, st.scene == v)) st.scene = v;
      }
      ImGui::EndCombo();
    }
    ImGui::SetNextItemWidth(w * 0.25f);
    ImGui::SliderInt("updates", &st.updates, 1, 20);
    ImGui::SameLine();
    ImGui::SetNextItemWidth(w * 0.25f);
    ImGui::SliderInt("runs", &st.runs, 1, 5);
    ImGui::SetNextItemWidth(w * 0.25f);
    ImGui::SliderInt("episodes", &st.episodes, 2, 40);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("episodes per set (per policy update)");
    ImGui::SameLine();
    ImGui::SetNextItemWidth(w * 0.25f);
    ImGui::SliderInt("threads", &st.threads, 1, 8);
    ImGui::EndDisabled();
    if (!busy) {
      if (ImGui::Button("Start learning")) {
        try {
          L.start();
        } catch (const std::exception& e) {
          s.set_message(e.what());
        }
      }
    } else if (ImGui::Button("Stop learning")) {
      L.stop();
    }
    ImGui::SameLine();
    ImGui::Text("%s", learning_state_name(L.state()));
    if (L.episodes_total() > 0) {
      char label[64];
      std::snprintf(label, sizeof label, "episodes %lld / %lld (run %d)", L.episodes_done(), L.episodes_total(), L.current_run() + 1);
      ImGui::ProgressBar(static_cast<float>(L.episodes_done()) / static_cast<float>(L.episodes_total()), ImVec2(w, 0), label);
    }
    if (!L.error().empty() && L.state() == LearningState::kFailed) {
      ImGui::PushTextWrapPos(0.0f);
      ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.3f, 1.0f), "%s", L.error().c_str());
      ImGui::PopTextWrapPos();
    }
    draw_rewards(L, w);
    draw_weights(L, w);
    ImGui::Separator();
    draw_runs(s, L, w);
  }

 private:
  void draw_skill_source(Studio& s, LearningController& L, float w) {
    if (L.skill()) {
      ImGui::TextWrapped("skill: %s (%d weights)", L.skill_source().c_str(), L.skill()->feedback_size());
    } else {
      ImGui::TextDisabled("no skill yet: build one in the recording panel, or load a file");
    }
    ImGui::SetNextItemWidth(w - 50.0f);
    ImGui::InputText("##skillpath", path_, sizeof path_);
    ImGui::SameLine();
    if (ImGui::Button("Load")) {
      try {
        L.load_skill(path_);
      } catch (const std::exception& e) {
        s.set_message(e.what());
      }
    }
  }

  static void draw_rewards(LearningController& L, float w) {
    const auto points = L.rewards();
    if (points.empty()) return;
    std::vector<ErrorBarPoint> pts;
    for (const auto& p : points) pts.push_back({static_cast<double>(p.set), p.mean, p.standard_error});
    ImGui::TextWrapped("mean reward per update (bars: standard error over runs)");
    plot_error_bars("##reward", pts, ImVec2(w, 90.0f), IM_COL32(120, 220, 140, 255));
    if (const auto& r = L.result()) {
      ImGui::Text("last set %.4g +- %.2g; zero feedback %.4g +- %.2g", r->sets.back().mean, r->sets.back().standard_error,
                  r->zero_feedback_mean, r->zero_feedback_standard_error);
    }
  }

  void draw_weights(LearningController& L, float w) {
    const Eigen::VectorXd theta = L.current_weights();
    const tasks::Skill& sk = *L.skill();
    if (theta.size() != sk.feedback_size()) return;
    ImGui::Text("current weights (policy mean) per phase");
    const int cols = sk.components() * 3;
    if (ImGui::BeginTable("weights", cols + 1, ImGuiTableFlags_Borders | ImGuiTableFlags_SizingStretchSame, ImVec2(w, 0))) {
      ImGui::TableSetupColumn("phase");
      static const char* axes[] = {"x", "y", "z"};
      for (int m = 0; m < 3; ++m) {
        for (int c = 0; c < sk.components(); ++c) {
          char h[16];
          std::snprintf(h, sizeof h, "%s c%d", axes[m], c + 1);
          ImGui::TableSetupColumn(strdup_static(h, m * sk.components() + c));
        }
      }
      ImGui::TableHeadersRow();
      for (int p = 0; p < sk.phase_count(); ++p) {
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::Text("%d", p + 1);
        for (int m = 0; m < 3; ++m) {
          for (int c = 0; c < sk.components(); ++c) {
            ImGui::TableNextColumn();
            ImGui::Text("%+.2f", feedback_weight(sk, theta, c, p, m));
          }
        }
      }
      ImGui::EndTable();
    }
  }

  // Column headers must outlive the table call; they are few and fixed, kept here.
  const char* strdup_static(const char* text, int slot) {
    std::snprintf(headers_[slot % 24], sizeof headers_[0], "%s", text);
    return headers_[slot % 24];
  }

  static void draw_runs(Studio& s, LearningController& L, float w) {
    SkillRunController& run = s.skill_run();
    ImGui::Text("Run in the viewport (%s)", L.settings.scene.c_str());
    const bool busy = run.active();
    ImGui::BeginDisabled(busy);
    auto start = [&](const Eigen::VectorXd& theta, const char* label) {
      try {
        run.start(L.skill(), theta, label, L.settings.scene);
      } catch (const std::exception& e) {
        s.set_message(e.what());
      }
    };
    if (ImGui::Button("learned")) start(L.learned_weights(), "learned");
    ImGui::SameLine();
    if (ImGui::Button("zero feedback")) start(Eigen::VectorXd::Zero(L.skill()->feedback_size()), "zero feedback");
    ImGui::EndDisabled();
    if (busy) {
      ImGui::SameLine();
      if (ImGui::Button("stop run")) run.stop();
      ImGui::ProgressBar(static_cast<float>(run.progress()), ImVec2(w, 0), run.waiting_for_scene() ? "loading the scene" : run.label().c_str());
    }
    if (!run.error().empty()) ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.3f, 1.0f), "%s", run.error().c_str());
    for (auto it = run.results().rbegin(); it != run.results().rend() && it - run.results().rbegin() < 4; ++it) {
      ImGui::Text("%-14s reward %.4g  %s", it->label.c_str(), it->reward, tasks::episode_status_name(it->status).c_str());
    }
  }

  char path_[512] = "tactus-recordings/skill_00.json";
  char headers_[24][16] = {};
};

}  // namespace

std::unique_ptr<Panel> make_learning_panel() { return std::make_unique<LearningPanel>(); }

}  // namespace tactus::app
