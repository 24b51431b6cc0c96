#include <algorithm>
#include <filesystem>
#include <thread>

#include "algorithms/common/angles.hpp"
#include "algorithms/common/error.hpp"
#include "engine/tasks/timeseries_experiment.hpp"
#include "headless/commands.hpp"

namespace tactus::cli {

namespace {

int default_threads() { return static_cast<int>(std::max(1u, std::thread::hardware_concurrency())); }

Json timeseries_json(const tasks::TimeseriesReproduction& rep) {
  const auto& r = rep.result;
  Json j;
  j["series"] = r.series.size();
  j["classes"] = r.classes;
  j["localization"] = r.localization;
  j["loo_1nn_accuracy"] = r.loo_1nn_accuracy;
  j["loo_1nn_accuracy_raw_dtw"] = r.loo_1nn_accuracy_raw;
  j["within_action_mean_similarity"] = r.within_mean;
  j["between_action_mean_similarity"] = r.between_mean;
  Json per = Json::object();
  for (std::size_t c = 0; c < r.classes.size(); ++c) per[r.classes[c]] = r.class_within_mean[c];
  j["within_mean_by_action"] = per;
  j["first_image_localization"] = {{"mean_position_error_cm", r.mean_position_error_cm},
                                   {"mean_angle_error_deg", r.mean_angle_error_deg},
                                   {"failed", r.failed_localizations}};
  if (!rep.actions.empty()) {
    double travel[2] = {0, 0}, frames[2] = {0, 0};
    int n[2] = {0, 0};
    for (const auto& a : rep.actions) {
      const int k = a.params.action == tasks::InHandAction::kPush ? 0 : 1;
      travel[k] += std::abs(a.travel_cm);
      frames[k] += a.frames;
      ++n[k];
    }
    j["actions"] = {{"push", {{"count", n[0]}, {"mean_travel_cm", n[0] ? travel[0] / n[0] : 0.0},
                              {"mean_frames", n[0] ? frames[0] / n[0] : 0.0}}},
                    {"pull", {{"count", n[1]}, {"mean_travel_cm", n[1] ? travel[1] / n[1] : 0.0},
                              {"mean_frames", n[1] ? frames[1] / n[1] : 0.0}}}};
  }
  Json files = Json::array();
  for (const auto& f : rep.files) files.push_back(f.string());
  j["files"] = files;
  if (!rep.dataset_file.empty()) j["grasp_dataset"] = rep.dataset_file.string();
  j["seconds"] = {{"grasps", rep.grasps_s}, {"actions", rep.actions_s}, {"analysis", rep.analysis_s}};
  return j;
}

}  // namespace

Command reproduce_timeseries_command() {
  CommandSpec spec{
      "reproduce timeseries",
      "the time-series experiment (thesis 4.3, Fig. 4.3): push and pull actions, DTW similarity, separation",
      "Collects a grasp dataset of the object and fits a voting model on it, records --count pushes and\n"
      "--count pulls (tactus-headless actions), localizes each series on its first image, aligns it,\n"
      "subtracts the first image, standardizes the cells and computes the DTW kernel similarity of every\n"
      "pair. Writes DIR/similarity.csv (cosine-normalized), dtw_raw.csv, series.csv, fig4_3.png, the\n"
      "dataset and the recordings, and reports leave-one-out 1-NN accuracy and the mean similarity\n"
      "within and between actions (docs/timeseries.md).",
      {{"--out", "DIR", "folder for every result (created if missing)"},
       {"--object", "NAME|PATH", "the held tool (default screwdriver)"},
       {"--count", "N", "actions of each kind, 2 .. 500 (default 30)"},
       {"--grasps", "N", "grasps of the localization dataset, 2 .. 1000 (default 40)"},
       {"--localization", "voting|true-pose", "first-image pose: voting model (default) or the simulator's truth"},
       {"--no-angle-prior", "", "take the best voting mode even when it is turned by more than 90 degrees"},
       {"--window", "W", "DTW Sakoe-Chiba half-width in frames, 0 .. 100000 (default: no window)"},
       {"--actions", "DIR", "analyse these recordings (*.jsonl) instead of recording new ones"},
       {"--threads", "T", "worker threads, 1 .. 256 (default: the machine's cores)"},
       {"--seed", "N", "seed of every random choice (default 0)"},
       {"--json", "", "print one JSON object"}}};
  return {spec, [](const Args& args) {
            tasks::TimeseriesReproductionOptions o;
            const std::filesystem::path dir = args.text("--out");
            o.object = args.text_or("--object", "screwdriver");
            o.actions.count = static_cast<int>(args.integer_or("--count", 30, 2, 500));
            o.grasps = tasks::default_grasp_options();
            o.grasps.count = static_cast<int>(args.integer_or("--grasps", o.grasps.count, 2, 1000));
            o.analysis.localization = tasks::series_localization_from_name(
                args.choice_or("--localization", {"voting", "true-pose"}, "voting"));
            o.analysis.angle_prior = !args.has("--no-angle-prior");
            o.analysis.window_frames = args.has("--window") ? static_cast<int>(args.integer("--window", 0, 100000)) : -1;
            if (args.has("--actions")) o.existing_actions = args.text("--actions");
            o.threads = static_cast<int>(args.integer_or("--threads", default_threads(), 1, 256));
            const auto rep = tasks::reproduce_timeseries(o, args.seed(), dir, [](const std::string& s) { progress(s); });
            Json j;
            j["out"] = dir.string();
            j["object"] = o.object;
            j["window_frames"] = o.analysis.window_frames;
            const Json t = timeseries_json(rep);
            for (auto it = t.begin(); it != t.end(); ++it) j[it.key()] = it.value();
            print_result(j, args.has("--json"));
            return 0;
          }};
}

Command reproduce_all_command() {
  CommandSpec spec{"reproduce all", "run every experiment of the thesis and write one report (in progress)", "", {}};
  return {spec, [](const Args&) { return 2; }};
}

}  // namespace tactus::cli
