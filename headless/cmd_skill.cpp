#include <cmath>
#include <filesystem>
#include <memory>

#include "algorithms/common/angles.hpp"
#include "algorithms/common/error.hpp"
#include "engine/io/localization_model_json.hpp"
#include "engine/io/recording.hpp"
#include "engine/io/skill_json.hpp"
#include "headless/commands.hpp"
#include "headless/skill_figures.hpp"

namespace tactus::cli {

Command skill_build_command() {
  CommandSpec spec{
      "skill build",
      "build a skill from demonstrations: alignment, PCA, phases, motion and sensory DMPs",
      "Reads every recording (*.jsonl) of DIR, aligns the frames with the first demonstration's in-hand\n"
      "pose, fits the principal components of the aligned frames, splits the movement into phases by\n"
      "spectral clustering of their kernel similarity, and fits the motion DMPs (the hand's x, y, z as\n"
      "the teacher commanded them) and the sensory DMPs (the normalized component scores) on the same\n"
      "frame times. The skill file (JSON) holds all of it and the feedback structure (components x phases\n"
      "x 3 weights). Figures: SKILL's folder gets <name>_fig3_1.png and <name>_fig3_2.png.\n"
      "A demonstration that did not run to its end (no closing line: killed; or closed by an error) is\n"
      "refused, exit 2 naming each, unless --allow-incomplete; the ones used are listed on stderr.",
      {{"--demos", "DIR", "folder of recordings (tactus-headless teach --out DIR)"},
       {"--out", "SKILL", "skill file to write (atomically)"},
       {"--components", "K", "principal components fed back, 1 .. 8 (default 2)"},
       {"--phases", "S", "action phases, 1 .. 6 (default 3)"},
       {"--kernels", "M", "kernels per DMP, 5 .. 200 (default 50)"},
       {"--align", "true-pose|voting|none", "how frames are aligned (default true-pose: the simulator's in-hand pose; voting: the estimate of --localization-model on each first image)"},
       {"--localization-model", "MODEL", "voting model of the tool (tactus-headless localize fit --method voting), stored in the skill"},
       {"--allow-incomplete", "", "also use demonstrations that did not run to their end (killed, or a failed write)"},
       {"--no-figures", "", "do not write the figures"},
       {"--seed", "N", "seed of the clustering (default 0)"},
       {"--json", "", "print one JSON object"}}};
  return {spec, [](const Args& args) {
            const std::filesystem::path dir = args.text("--demos");
            const std::filesystem::path out = args.text("--out");
            tasks::SkillBuildOptions o;
            o.components = static_cast<int>(args.integer_or("--components", 2, 1, 8));
            o.phases = static_cast<int>(args.integer_or("--phases", 3, 1, 6));
            o.kernels = static_cast<int>(args.integer_or("--kernels", 50, 5, 200));
            o.alignment = tasks::alignment_from_name(args.choice_or("--align", {"true-pose", "voting", "none"}, "true-pose"));
            const std::string model_path = args.text_or("--localization-model", "");
            if (o.alignment == tasks::Alignment::kVoting) {
              if (model_path.empty()) {
                throw InputError("tactus-headless skill build: --align voting needs --localization-model MODEL "
                                 "(tactus-headless localize fit --data GRASPS --method voting --out MODEL)");
              }
              auto model = io::read_localization_model(model_path);
              if (localization::model_method(model.model) != localization::Method::kVoting) {
                throw InputError("tactus-headless skill build: --localization-model " + model_path + ": a " +
                                 localization::method_name(localization::model_method(model.model)) +
                                 " model; --align voting needs a voting model");
              }
              o.localizer = std::make_shared<const io::LocalizationModelFile>(std::move(model));
            } else if (!model_path.empty()) {
              throw InputError("tactus-headless skill build: --localization-model is used by --align voting only");
            }
            o.seed = args.seed();
            std::vector<io::Recording> demos;
            std::vector<std::string> names;
            Json used = Json::array();
            std::string refused;
            for (const auto& f : io::recording_files(dir)) {
              io::Recording r = io::read_recording(f);
              const std::string state = io::completeness(r);
              // A version 1 file cannot say; refusing it would strand every older data set.
              const bool incomplete = !io::is_complete(r) && r.version >= 2;
              if (incomplete && !args.has("--allow-incomplete")) {
                refused += "\n  " + f.string() + ": " + state;
                continue;
              }
              used.push_back({{"file", f.string()}, {"completeness", state}});
              demos.push_back(std::move(r));
              names.push_back(f.string());
            }
            if (!refused.empty()) {
              throw InputError("tactus-headless skill build: incomplete demonstrations in '" + dir.string() + "'" + refused +
                               "\n(re-record them, remove them, or pass --allow-incomplete to use them anyway)");
            }
            std::string list;
            for (const auto& u : used) list += "\n  " + u["file"].get<std::string>() + ": " + u["completeness"].get<std::string>();
            progress("skill build: using " + std::to_string(used.size()) + " demonstrations" + list);
            tasks::SkillBuildReport report;
            const tasks::Skill skill = tasks::build_skill(demos, names, o, &report);
            io::save_skill(out, skill);
            Json j;
            j["skill"] = out.string();
            j["demonstrations"] = names.size();
            j["demonstrations_used"] = used;
            j["frames"] = report.clusters.size();
            j["components"] = skill.components();
            Json ratio = Json::array();
            for (int c = 0; c < skill.components(); ++c) ratio.push_back(skill.pca.explained_variance_ratio()[c]);
            j["explained_variance_ratio"] = ratio;
            j["phase_boundaries_normalized"] = skill.phase_summary.boundaries_normalized;
            Json per_demo = Json::array();
            for (const auto& b : skill.phase_summary.demo_boundaries_s) per_demo.push_back(b);
            j["phase_boundaries_s"] = per_demo;
            j["feedback_weights"] = skill.feedback_size();
            j["alignment"] = tasks::alignment_name(skill.alignment);
            if (skill.alignment == tasks::Alignment::kVoting) {
              // How far each demonstration's first-image estimate is from the recorded truth.
              Json errors = Json::array();
              for (std::size_t d = 0; d < demos.size(); ++d) {
                const auto& truth = demos[d].frames.front().object_in_hand;
                if (!truth) continue;
                const Se2 t{0.01 * truth->x_cm, 0.01 * truth->y_cm, deg_to_rad(truth->angle_deg)};
                const Se2& e = report.first_pose[d];
                errors.push_back({{"demo", d}, {"position_error_cm", 100.0 * std::hypot(e.x - t.x, e.y - t.y)},
                                  {"angle_error_deg", std::abs(rad_to_deg(angle_diff(e.theta, t.theta)))}});
              }
              j["alignment_first_image_errors"] = errors;
            }
            if (!args.has("--no-figures")) {
              const auto base = out.parent_path() / out.stem();
              const auto f31 = base.string() + "_fig3_1.png", f32 = base.string() + "_fig3_2.png";
              write_component_figure(f31, skill, report);
              write_phase_figure(f32, skill, report);
              j["figures"] = {f31, f32};
            }
            print_result(j, args.has("--json"));
            return 0;
          }};
}

}  // namespace tactus::cli
