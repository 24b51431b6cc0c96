#include <cmath>
#include <filesystem>
#include <memory>

#include "algorithms/common/angles.hpp"
#include "algorithms/common/error.hpp"
#include "engine/io/localization_model_json.hpp"
#include "engine/io/recording.hpp"
#include "engine/io/skill_json.hpp"
#include "headless/commands.hpp"
#include "engine/report/skill_figures.hpp"
#include "engine/report/skill_report.hpp"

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
            const auto picked = report::read_demonstrations(dir, args.has("--allow-incomplete"), "tactus-headless skill build");
            const std::vector<io::Recording>& demos = picked.recordings;
            const std::vector<std::string>& names = picked.names;
            std::string list;
            for (std::size_t d = 0; d < demos.size(); ++d) list += "\n  " + names[d] + ": " + io::completeness(demos[d]);
            progress("skill build: using " + std::to_string(demos.size()) + " demonstrations" + list);
            tasks::SkillBuildReport report;
            const tasks::Skill skill = tasks::build_skill(demos, names, o, &report);
            io::save_skill(out, skill);
            Json j = report::skill_build_json(out, names, demos, skill, report);
            if (!args.has("--no-figures")) {
              const auto base = out.parent_path() / out.stem();
              const auto f31 = base.string() + "_fig3_1.png", f32 = base.string() + "_fig3_2.png";
              report::write_component_figure(f31, skill, report);
              report::write_phase_figure(f32, skill, report);
              j["figures"] = {f31, f32};
            }
            print_result(j, args.has("--json"));
            return 0;
          }};
}

}  // namespace tactus::cli
