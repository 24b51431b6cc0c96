// tactus-headless reproduce localization: the thesis's in-hand localization experiment (section
// 4.2, Tables 4.1 and 4.2, Fig. 2.3) in simulation (engine/tasks/localization_reproduction.hpp).
#include <algorithm>
#include <chrono>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "algorithms/common/angles.hpp"
#include "algorithms/common/error.hpp"
#include "engine/tasks/localization_reproduction.hpp"
#include "headless/commands.hpp"

namespace tactus::cli {

namespace {

namespace loc = localization;

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream s(text);
  std::string item;
  while (std::getline(s, item, ',')) out.push_back(item);
  if (!text.empty() && text.back() == ',') out.emplace_back();
  return out;
}

}  // namespace

Command reproduce_localization_command() {
  CommandSpec spec{
      "reproduce localization",
      "thesis Tables 4.1/4.2 and Fig. 2.3 in simulation: grasps of five tools, loo and l10o of every method",
      "Collects --grasps grasps of each tool (hammer, screwdriver, tape, saw, spatula) at random\n"
      "reachable in-hand poses with one grip force, then runs leave-one-out and leave-ten-out\n"
      "cross-validation of every method with the library defaults (docs/localization.md). Writes to\n"
      "DIR: table_4_1.md/.csv and table_4_2.md/.csv (ours beside the thesis's numbers),\n"
      "fig_2_3_aligned_clouds.png (a model cloud and a new grasp aligned by ICP) and\n"
      "grasps_NAME.jsonl (the raw grasps). Same seed, same files, whatever --threads is.",
      {{"--out", "DIR", "output directory (created if needed)"},
       {"--seed", "N", "seed of the grasps, the l10o groups and PHOR's draws (default 1)"},
       {"--methods", "LIST", "comma-separated subset of phor,voting,icp, in table column order (default phor,voting,icp)"},
       {"--objects", "LIST", "comma-separated object names or files (default hammer,screwdriver,tape,saw,spatula)"},
       {"--grasps", "N", "grasps per object, 3 .. 10000 (default 40, as the thesis)"},
       {"--group-size", "N", "grasps per held-out group of l10o, 1 .. grasps - 1 (default 10)"},
       {"--force", "N", "grip force of every grasp, 0.5 .. 200 N (default 15)"},
       {"--angle-prior", "training|any", "reachable angles from the training grasps, or any angle as in the thesis (default training)"},
       {"--frames", "K", "new evidence: frames recorded per grasp at rest, 1 .. 100 (default 1: the thesis)"},
       {"--regrasp-cm", "D", "new evidence: re-grasp D cm further along the handle, -10 .. 10 (default: none)"},
       {"--phases", "", "new evidence: also record and fuse the frames of the closing, the settling and a 5 mm lift"},
       {"--calibration-folds", "F", "inner folds of the spread calibration on each fold's training grasps, 0 = the raw spread, 0 .. 100 (default 5)"},
       {"--regrasp-objects", "LIST", "comma-separated objects that get the re-grasp (default hammer)"},
       {"--threads", "N", "worker threads, 1 .. 64 (default: the hardware's; results do not depend on it)"},
       {"--json", "", "print one JSON object"}}};
  return {spec, [](const Args& args) {
            tasks::LocalizationReproductionOptions o;
            const std::string out_dir = args.text("--out");
            o.seed = args.has("--seed") ? args.seed() : 1;
            if (args.has("--methods")) {
              o.methods.clear();
              for (const auto& name : split_list(args.text("--methods"))) {
                if (name != "phor" && name != "voting" && name != "icp") {
                  throw InputError(args.prefix() + ": --methods: '" + name +
                                   "' is not a method; give a comma-separated subset of phor,voting,icp");
                }
                const loc::Method m = loc::method_from_name(name);
                for (auto prev : o.methods) {
                  if (prev == m) throw InputError(args.prefix() + ": --methods: '" + name + "' is listed twice");
                }
                o.methods.push_back(m);
              }
            }
            if (args.has("--objects")) {
              o.objects = split_list(args.text("--objects"));
              for (const auto& name : o.objects) {
                if (name.empty()) {
                  throw InputError(args.prefix() + ": --objects: empty name; give comma-separated object names, e.g. hammer,saw");
                }
              }
            }
            o.grasps_per_object = static_cast<int>(args.integer_or("--grasps", 40, 3, 10000));
            o.group_size = static_cast<int>(args.integer_or("--group-size", 10, 1, 9999));
            if (o.group_size >= o.grasps_per_object) {
              throw InputError(args.prefix() + ": --group-size: " + std::to_string(o.group_size) +
                               " must be below --grasps (" + std::to_string(o.grasps_per_object) + ")");
            }
            o.grip_force_n = args.number_or("--force", 15.0, 0.5, 200.0);
            const bool prior = args.choice_or("--angle-prior", {"training", "any"}, "training") == "training";
            o.setup.params.voting.prior.from_training = prior;
            o.setup.params.icp.prior.from_training = prior;
            o.setup.params.phor.prior.from_training = prior;
            o.frames_per_grasp = static_cast<int>(args.integer_or("--frames", 1, 1, 100));
            if (args.has("--regrasp-cm")) o.regrasp_cm = args.number("--regrasp-cm", -10.0, 10.0);
            if (args.has("--regrasp-objects")) {
              if (!o.regrasp_cm) throw InputError(args.prefix() + ": --regrasp-objects needs --regrasp-cm");
              o.regrasp_objects = split_list(args.text("--regrasp-objects"));
              for (const auto& name : o.regrasp_objects) {
                if (std::find(o.objects.begin(), o.objects.end(), name) == o.objects.end()) {
                  throw InputError(args.prefix() + ": --regrasp-objects: '" + name + "' is not one of the --objects");
                }
              }
            }
            o.phases = args.has("--phases");
            o.setup.calibration_folds = static_cast<int>(args.integer_or("--calibration-folds", 5, 0, 100));
            o.evidence_setup.calibration_folds = o.setup.calibration_folds;
            o.evidence_setup.params = o.setup.params;
            o.threads = static_cast<int>(args.integer_or("--threads", 0, 1, 64));
            o.progress = [](const std::string& line) { progress(line); };
            const auto start = std::chrono::steady_clock::now();
            const tasks::LocalizationReproduction r = tasks::reproduce_localization(o);
            const auto files = tasks::write_localization_reproduction(r, out_dir);
            const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            Json out;
            out["out"] = out_dir;
            out["seed"] = o.seed;
            out["grip_force_n"] = o.grip_force_n;
            out["grasps_per_object"] = o.grasps_per_object;
            Json rows = Json::array();
            for (const auto& row : r.rows) {
              rows.push_back({{"object", row.object},
                              {"method", loc::method_name(row.method)},
                              {"loo_position_cm", row.loo_position_cm},
                              {"loo_angle_deg", row.loo_angle_deg},
                              {"l10o_position_cm", row.l10o_position_cm},
                              {"l10o_angle_deg", row.l10o_angle_deg}});
            }
            out["rows"] = std::move(rows);
            Json written = Json::array();
            for (const auto& f : files) written.push_back(f.string());
            out["files"] = std::move(written);
            out["wall_time_s"] = seconds;
            if (tasks::has_new_evidence(o)) {
              Json ev = Json::array();
              for (const auto& obj : r.objects) {
                for (std::size_t m = 0; m < o.methods.size(); ++m) {
                  ev.push_back({{"object", obj.object},
                                {"method", loc::method_name(o.methods[m])},
                                {"loo_position_cm", obj.loo_evidence[m].mean_position_error_cm},
                                {"loo_angle_deg", obj.loo_evidence[m].mean_angle_error_deg},
                                {"l10o_position_cm", obj.l10o_evidence[m].mean_position_error_cm},
                                {"l10o_angle_deg", obj.l10o_evidence[m].mean_angle_error_deg}});
                }
              }
              out["rows_evidence"] = std::move(ev);
            }
            if (!args.has("--json")) {
              std::cout << tasks::localization_table_markdown(r, tasks::CrossValidation::kLeaveOneOut) << "\n"
                        << tasks::localization_table_markdown(r, tasks::CrossValidation::kLeaveGroupOut) << "\n";
              if (tasks::has_new_evidence(o)) {
                std::cout << tasks::localization_table_markdown(r, tasks::CrossValidation::kLeaveOneOut, true) << "\n"
                          << tasks::localization_table_markdown(r, tasks::CrossValidation::kLeaveGroupOut, true) << "\n";
              }
            }
            print_result(out, args.has("--json"));
            return 0;
          }};
}

}  // namespace tactus::cli
