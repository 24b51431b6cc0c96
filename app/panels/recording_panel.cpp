// Recording: record / stop / save / discard a take (streamed to disk while it is recorded), the
// take's timeline, the session's demonstrations, replay of one, and building a skill from the
// selected ones in the background (as `tactus-headless skill build`).
#include <imgui.h>

#include <algorithm>
#include <cstdio>

#include "app/panels/panel.hpp"
#include "app/studio.hpp"

namespace tactus::app {

namespace {

class RecordingPanel final : public Panel {
 public:
  const char* title() const override { return "Recording"; }

  void draw(PanelContext& ctx) override {
    Studio& s = ctx.studio;
    RecordingController& rec = s.recording();
    const float w = ImGui::GetContentRegionAvail().x;
    draw_take(s, rec, w);
    ImGui::Separator();
    draw_demos(s, rec, w);
    if (rec.replay() != nullptr) {
      ImGui::Separator();
      draw_replay(rec, w);
    }
    ImGui::Separator();
    draw_build(s, rec, w);
  }

 private:
  static void draw_take(Studio& s, RecordingController& rec, float w) {
    const TakeState st = rec.state();
    if (st == TakeState::kRecording) {
      if (ImGui::Button("Stop (F5)")) s.post(intent::StopRecording{});
    } else {
      if (ImGui::Button("Record (F5)")) s.post(intent::ToggleRecording{});
    }
    ImGui::SameLine();
    ImGui::BeginDisabled(st == TakeState::kIdle);
    if (ImGui::Button("Save (Ctrl+S)")) s.post(intent::SaveTake{});
    ImGui::SameLine();
    if (ImGui::Button("Discard")) s.post(intent::DiscardTake{});
    ImGui::EndDisabled();
    const Timeline& tl = rec.timeline();
    if (!rec.error().empty()) {
      ImGui::PushTextWrapPos(0.0f);
      ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.3f, 1.0f), "%s", rec.error().c_str());
      ImGui::PopTextWrapPos();
    }
    switch (st) {
      case TakeState::kIdle:
        ImGui::PushTextWrapPos(0.0f);
        ImGui::TextDisabled("drag the gripper while recording; frames go to disk as they come");
        ImGui::PopTextWrapPos();
        break;
      case TakeState::kRecording:
        ImGui::TextColored(ImVec4(1.0f, 0.35f, 0.3f, 1.0f), "REC %.1f s, %lld frames", tl.duration_s(), rec.take_frames());
        break;
      case TakeState::kStopped: ImGui::Text("take: %.1f s, %lld frames: save or discard", tl.duration_s(), rec.take_frames()); break;
    }
    if (st != TakeState::kIdle) {
      ImGui::TextDisabled("%s", rec.take_path().string().c_str());
      if (!tl.max_kpa.empty()) {
        char overlay[48];
        std::snprintf(overlay, sizeof overlay, "max pressure %.1f kPa", static_cast<double>(tl.max_kpa.back()));
        const float hi = std::max(5.0f, *std::max_element(tl.max_kpa.begin(), tl.max_kpa.end()));
        ImGui::PlotLines("##take", tl.max_kpa.data(), static_cast<int>(tl.max_kpa.size()), 0, overlay, 0.0f, hi, ImVec2(w, 36));
      }
    }
  }

  static void draw_demos(Studio& s, RecordingController& rec, float w) {
    auto& demos = rec.demos();
    ImGui::Text("Demonstrations (%zu)", demos.size());
    ImGui::SameLine();
    if (ImGui::SmallButton("add folder's")) {
      try {
        const int n = rec.add_folder(rec.settings().dir);
        s.set_message("added " + std::to_string(n) + " recordings of " + rec.settings().dir.string());
      } catch (const std::exception& e) {
        s.set_message(e.what());
      }
    }
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("add the recordings of %s (e.g. from tactus-headless teach)", rec.settings().dir.string().c_str());
    if (demos.empty()) {
      ImGui::TextDisabled("none yet: record and save a take");
      return;
    }
    if (ImGui::BeginTable("demos", 4, ImGuiTableFlags_SizingFixedFit | ImGuiTableFlags_ScrollY, ImVec2(w, std::min(140.0f, 24.0f * (1 + demos.size()))))) {
      ImGui::TableSetupColumn("use");
      ImGui::TableSetupColumn("file", ImGuiTableColumnFlags_WidthStretch);
      ImGui::TableSetupColumn("s / kPa");
      ImGui::TableSetupColumn("");
      for (std::size_t i = 0; i < demos.size(); ++i) {
        auto& d = demos[i];
        ImGui::PushID(static_cast<int>(i));
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::Checkbox("##sel", &d.selected);
        ImGui::TableNextColumn();
        if (d.completeness == "complete") {
          ImGui::TextUnformatted(d.path.filename().string().c_str());
        } else {
          ImGui::TextColored(d.complete ? ImVec4(0.8f, 0.8f, 0.5f, 1.0f) : ImVec4(1.0f, 0.45f, 0.35f, 1.0f), "%s (%s)",
                             d.path.filename().string().c_str(), d.complete ? "?" : "incomplete");
        }
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s\n%d frames\n%s", d.path.string().c_str(), d.frames, d.completeness.c_str());
        ImGui::TableNextColumn();
        ImGui::Text("%.1f / %.0f", d.duration_s, d.max_kpa);
        ImGui::TableNextColumn();
        if (ImGui::SmallButton("replay")) {
          try {
            rec.open_replay(static_cast<int>(i));
          } catch (const std::exception& e) {
            s.set_message(e.what());
          }
        }
        ImGui::PopID();
      }
      ImGui::EndTable();
    }
  }

  static void draw_replay(RecordingController& rec, float w) {
    Replay& r = *rec.replay();
    ImGui::Text("Replay: %s", rec.demos()[static_cast<std::size_t>(r.demo)].path.filename().string().c_str());
    if (ImGui::Button(r.playing ? "Pause##replay" : "Play##replay")) {
      if (!r.playing && r.t_s >= r.duration_s()) r.t_s = 0.0;
      r.playing = !r.playing;
    }
    ImGui::SameLine();
    if (ImGui::Button("Close##replay")) {
      rec.close_replay();
      return;
    }
    ImGui::SameLine();
    float t = static_cast<float>(r.t_s);
    ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x);
    if (ImGui::SliderFloat("##t", &t, 0.0f, static_cast<float>(r.duration_s()), "%.2f s")) {
      r.t_s = t;
      r.playing = false;
    }
    // The replay's timeline: the largest cell pressure of every frame, the shown frame marked.
    std::vector<float> kpa;
    kpa.reserve(r.recording.frames.size());
    for (const auto& f : r.recording.frames) kpa.push_back(f.sensors.pressure.pressure_kpa.size() > 0 ? static_cast<float>(f.sensors.pressure.pressure_kpa.maxCoeff()) : 0.0f);
    const ImVec2 o = ImGui::GetCursorScreenPos();
    const float hi = std::max(5.0f, *std::max_element(kpa.begin(), kpa.end()));
    ImGui::PlotLines("##replay_tl", kpa.data(), static_cast<int>(kpa.size()), 0, "max pressure", 0.0f, hi, ImVec2(w, 36));
    const float x = o.x + w * static_cast<float>(r.frame_index()) / static_cast<float>(std::max<std::size_t>(1, kpa.size() - 1));
    ImGui::GetWindowDrawList()->AddLine(ImVec2(x, o.y), ImVec2(x, o.y + 36), IM_COL32(255, 80, 80, 255), 2.0f);
    ImGui::TextDisabled("heat maps show the replay; the viewport its hand path");
  }

  void draw_build(Studio& s, RecordingController& rec, float w) {
    ImGui::TextUnformatted("Skill from the selected demonstrations");
    ImGui::SetNextItemWidth(w * 0.3f);
    ImGui::SliderInt("components", &options_.components, 1, 8);
    ImGui::SetNextItemWidth(w * 0.3f);
    ImGui::SliderInt("phases", &options_.phases, 1, 6);
    int selected = 0;
    for (const auto& d : rec.demos()) selected += d.selected ? 1 : 0;
    ImGui::BeginDisabled(rec.building() || selected == 0);
    char label[48];
    std::snprintf(label, sizeof label, "Build skill (%d demos)", selected);
    if (ImGui::Button(label)) rec.build_skill(options_);
    ImGui::EndDisabled();
    if (rec.building() && rec.build_progress() != nullptr) {
      ImGui::ProgressBar(static_cast<float>(rec.build_progress()->fraction()), ImVec2(w, 0), rec.build_progress()->stage().c_str());
    } else if (!rec.build_error().empty()) {
      ImGui::PushTextWrapPos(0.0f);
      ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.3f, 1.0f), "%s", rec.build_error().c_str());
      ImGui::PopTextWrapPos();
    } else if (const auto& sk = rec.last_skill()) {
      ImGui::TextWrapped("%s: %d demos, %d frames, %d phases (learning panel uses it)", sk->path.string().c_str(), sk->demonstrations,
                         sk->frames, sk->skill->phase_count());
    }
    (void)s;
  }

  tasks::SkillBuildOptions options_;
};

}  // namespace

std::unique_ptr<Panel> make_recording_panel() { return std::make_unique<RecordingPanel>(); }

}  // namespace tactus::app
