// reproduce all / reproduce timeseries: every experiment of the thesis in one command, and the
// time-series experiment alone. docs/reproduction.md describes the report, docs/timeseries.md the
// time-series experiment.
#include <algorithm>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <optional>
#include <thread>

#include "algorithms/common/angles.hpp"
#include "algorithms/common/error.hpp"
#include "algorithms/common/rng.hpp"
#include "engine/io/atomic_file.hpp"
#include "engine/io/csv.hpp"
#include "engine/io/json_fields.hpp"
#include "engine/io/recording.hpp"
#include "engine/io/skill_json.hpp"
#include "engine/scene/scene_spec.hpp"
#include "engine/tasks/demonstration.hpp"
#include "engine/tasks/learning.hpp"
#include "engine/tasks/learning_checkpoint.hpp"
#include "engine/tasks/reproduction.hpp"
#include "engine/tasks/skill.hpp"
#include "engine/tasks/timeseries_experiment.hpp"
#include "headless/commands.hpp"
#include "headless/json_util.hpp"
#include "engine/report/learning_report.hpp"
#include "engine/report/skill_figures.hpp"

namespace tactus::cli {

namespace {

namespace fs = std::filesystem;
namespace loc = localization;
using tasks::fixed;

int default_threads() { return static_cast<int>(std::max(1u, std::thread::hardware_concurrency())); }

fs::path make_dir(const fs::path& dir, const std::string& option) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (!fs::is_directory(dir)) throw InputError("tactus-headless reproduce: " + option + ": cannot create directory '" + dir.string() + "'");
  return dir;
}

// Paths relative to `base` (the folder the JSON is written to), so results do not depend on where they were made.
Json timeseries_json(const tasks::TimeseriesReproduction& rep, const fs::path& base) {
  const auto rel = [&](const fs::path& p) { return p.lexically_relative(base).generic_string(); };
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
    Json actions = Json::object();
    for (const auto kind : {tasks::InHandAction::kPush, tasks::InHandAction::kPull}) {
      double travel = 0, turn = 0, frames = 0, change = 0;
      int n = 0;
      for (const auto& a : rep.actions) {
        if (a.params.action != kind) continue;
        travel += a.travel_cm;
        turn += std::abs(a.turn_deg);
        frames += a.frames;
        change += a.max_image_change_kpa;
        ++n;
      }
      const double d = std::max(1, n);
      actions[tasks::action_name(kind)] = {{"count", n},
                                           {"mean_travel_cm", travel / d},
                                           {"mean_abs_turn_deg", turn / d},
                                           {"mean_frames", frames / d},
                                           {"mean_max_image_change_kpa", change / d}};
    }
    j["actions"] = actions;
  }
  Json files = Json::array();
  for (const auto& f : rep.files) files.push_back(rel(f));
  j["files"] = files;
  if (!rep.dataset_file.empty()) j["grasp_dataset"] = rel(rep.dataset_file);
  return j;
}

// Everything `reproduce all` runs, with the thesis's counts or the tiny ones of --quick.
struct AllConfig {
  bool quick = false;
  tasks::LocalizationReproductionOptions localization;  // `reproduce localization`'s defaults
  tasks::TimeseriesReproductionOptions timeseries;
  int demos = 4;
  tasks::SkillBuildOptions skill;
  std::string demo_scene = "scrape";
  tasks::LearnOptions learn;  // its defaults are the learn command's
  std::vector<std::string> learn_scenes = {"scrape-elevated", "scrape-ramp"};
  int threads = 1;
};

AllConfig make_config(bool quick, int threads) {
  AllConfig c;
  c.quick = quick;
  c.threads = threads;
  c.localization.threads = threads;
  c.timeseries.threads = threads;
  c.timeseries.grasps = tasks::default_grasp_options();
  c.learn.threads = threads;
  if (quick) {
    c.localization.objects = {"screwdriver", "tape"};
    c.localization.grasps_per_object = 8;
    c.localization.group_size = 4;
    // Two inner folds instead of five: the spread calibration's PHOR models were four fifths of
    // a quick run's CPU time (116 of 140 s), and two folds run the same code.
    c.localization.setup.calibration_folds = 2;
    c.localization.evidence_setup.calibration_folds = 2;
    c.timeseries.actions.count = 3;
    c.timeseries.grasps.count = 10;
    c.demos = 2;
    c.learn.updates = 1;
    c.learn.episodes = 2;
    c.learn.runs = 1;
  }
  return c;
}

struct LearnedTask {
  std::string scene;
  tasks::LearnResult result;
};

Json learning_json(const std::string& scene, const tasks::Skill& skill, const tasks::LearnResult& r) {
  Json j = report::learning_sets_json(scene, r);
  j["mean_abs_weight_by_phase"] = tasks::mean_abs_weight_by_phase(skill, r.final_mean_over_runs);
  j["final_weights"] = std::vector<double>(r.final_mean_over_runs.data(), r.final_mean_over_runs.data() + r.final_mean_over_runs.size());
  j["episodes"] = r.episodes_run;
  j["simulated_s"] = r.simulated_s;
  return j;
}

std::string now_utc() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M UTC", &tm);
  return buf;
}

// ------------------------------------------------------------------ the report

std::string localization_section(const tasks::LocalizationTables& t) {
  // The tables are `reproduce localization`'s (engine/tasks/localization_reproduction.hpp).
  const auto& r = t.result;
  std::string s = "## 1. In-hand localization (thesis 4.2, Tables 4.1 and 4.2)\n\n";
  s += "Simulated grasp datasets: " + std::to_string(r.options.grasps_per_object) +
       " grasps per object at random reachable poses (the object files' ranges), grip force " +
       fixed(r.options.grip_force_n, 0) + " N, one frame after settling. Cells: ours (thesis). " +
       "Position error in cm, angle error in degrees, mean absolute over the trials. Leave-ten-out maps the " +
       "held-out grasps into one frame by their true relative poses (docs/localization.md).\n\n";
  s += "**Table 4.1 analogue: leave-one-out.**\n\n" +
       tasks::localization_table_markdown(r, tasks::CrossValidation::kLeaveOneOut) + "\n";
  s += "**Table 4.2 analogue: leave-" + std::to_string(r.options.group_size) + "-out.**\n\n" +
       tasks::localization_table_markdown(r, tasks::CrossValidation::kLeaveGroupOut) + "\n";
  std::string cells;
  for (std::size_t i = 0; i < t.mean_active_cells.size(); ++i) {
    cells += (i ? ", " : "") + r.objects[i].object + " " + fixed(t.mean_active_cells[i], 1);
  }
  s += "Pressed cells per grasp (both pads, mean): " + cells + " (thesis: 11 to 32 observations per grip).\n\n";
  s += "Raw: `localization/tables.csv`, `localization/tables.json`, `localization/table_4_1.csv`, "
       "`localization/table_4_2.csv`, datasets `localization/grasps_*.jsonl`, aligned clouds "
       "`localization/fig_2_3_aligned_clouds.png`.\n\n";
  return s;
}

std::string timeseries_section(const tasks::TimeseriesReproduction& rep, const AllConfig& c) {
  const auto& r = rep.result;
  std::string s = "## 2. Tactile time series (thesis 3.4 and 4.3, Figure 4.3)\n\n";
  int n_push = 0, n_pull = 0;
  for (const auto& x : r.series) (x.task == "push" ? n_push : n_pull)++;
  s += std::to_string(n_push) + " pushes and " + std::to_string(n_pull) + " pulls of the " + c.timeseries.object +
       " in the gripper (protocol: docs/timeseries.md; handle angle, start position, push direction, distance and " +
       "speed drawn per action). Each series was localized on its first image (" + r.localization +
       (r.localization == "voting" ? ", model fitted on " + std::to_string(c.timeseries.grasps.count) + " simulated grasps" : "") +
       "), aligned to one reference pose, the first image subtracted, the cells standardized; then the DTW kernel " +
       "similarity of every pair, cosine-normalized.\n\n";
  s += "![Figure 4.3 analogue](timeseries/fig4_3.png)\n\n";
  std::vector<std::vector<std::string>> rows = {
      {"leave-one-out 1-NN accuracy (normalized DTW)", fixed(100.0 * r.loo_1nn_accuracy, 1) + " %", "not reported; the heat map shows \"a clear distinction\""},
      {"leave-one-out 1-NN accuracy (raw DTW sums)", fixed(100.0 * r.loo_1nn_accuracy_raw, 1) + " %", "-"},
      {"mean similarity within an action", fixed(r.within_mean, 4), "-"},
      {"mean similarity between actions", fixed(r.between_mean, 4), "-"},
      {"first-image localization error", fixed(r.mean_position_error_cm, 2) + " cm, " + fixed(r.mean_angle_error_deg, 1) + " deg",
       "\"inexact localization\""},
  };
  for (std::size_t k = 0; k < r.classes.size(); ++k) {
    rows.push_back({"mean similarity within " + r.classes[k], fixed(r.class_within_mean[k], 4), "-"});
  }
  s += tasks::markdown_table({"measure", "ours", "thesis"}, rows, false) + "\n";
  if (!rep.actions.empty()) {
    double travel[2] = {0, 0};
    int n[2] = {0, 0};
    for (const auto& a : rep.actions) {
      const int k = a.params.action == tasks::InHandAction::kPush ? 0 : 1;
      travel[k] += a.travel_cm;
      ++n[k];
    }
    s += "The handle moved through the grip by " + fixed(travel[0] / std::max(1, n[0]), 1) + " cm per push and " +
         fixed(travel[1] / std::max(1, n[1]), 1) + " cm per pull on average (simulator's in-hand pose).\n\n";
  }
  s += "Raw: `timeseries/similarity.csv` (normalized), `timeseries/dtw_raw.csv`, `timeseries/series.csv`, recordings "
       "`timeseries/actions/*.jsonl`.\n\n";
  return s;
}

std::string skill_section(const tasks::Skill& skill, const tasks::SkillBuildReport& report, const AllConfig& c) {
  std::string s = "## 3. Skill from demonstrations (thesis 3.1-3.3, Figures 3.1 and 3.2)\n\n";
  s += std::to_string(c.demos) + " scripted scraping demonstrations in the scene `" + c.demo_scene +
       "` (tasks::record_scrape_demonstration), built into a skill (tasks::build_skill, default options): " +
       std::to_string(skill.components()) + " principal components, " + std::to_string(skill.phase_count()) +
       " phases, " + std::to_string(skill.feedback_size()) + " feedback weights (thesis: 2 components x 3 phases x 3 " +
       "motion dimensions = 18).\n\n";
  s += "![Figure 3.1 analogue](skill/fig3_1.png)\n\n![Figure 3.2 analogue](skill/fig3_2.png)\n\n";
  std::string ratio;
  const Eigen::VectorXd evr = skill.pca.explained_variance_ratio();
  for (int k = 0; k < skill.components(); ++k) ratio += (k ? ", " : "") + fixed(100.0 * evr[k], 1) + " %";
  std::string bounds;
  for (std::size_t k = 0; k < skill.phase_summary.boundaries_normalized.size(); ++k) {
    bounds += (k ? ", " : "") + fixed(skill.phase_summary.boundaries_normalized[k], 2);
  }
  s += tasks::markdown_table({"measure", "ours"},
                             {{"frames (all demonstrations)", std::to_string(report.clusters.size())},
                              {"explained variance of the components", ratio},
                              {"phase boundaries (fraction of the movement)", bounds}}, false) +
       "\n";
  s += "Raw: `skill/skill.json`, demonstrations `skill/demos/*.jsonl`.\n\n";
  return s;
}

std::string learning_section(const std::vector<LearnedTask>& tasks_done, const tasks::Skill& skill, const AllConfig& c) {
  std::string s = "## 4. Learning tactile feedback with REPS (thesis 3.5 and 4.4, Figure 4.4)\n\n";
  s += std::to_string(c.learn.runs) + " runs per task, " + std::to_string(c.learn.updates) + " policy updates of " +
       std::to_string(c.learn.episodes) + " episodes each, then one evaluation set (initial sigma " +
       fixed(c.learn.initial_sigma, 2) + ", epsilon " + fixed(c.learn.epsilon, 2) +
       "; the defaults of tasks::LearnOptions, as the learn command). Reward: minus the mean squared deviation of " +
       "the sensed from the desired components per unit time (higher is better). Thesis: 3 runs, 6 updates of 20 " +
       "episodes, 18 weights; the mean reward rises and its standard error shrinks in both tasks.\n\n";
  s += "![Figure 4.4 analogue](learning/fig4_4.png)\n\n";
  std::vector<std::string> header = {"set"};
  for (const auto& t : tasks_done) header.push_back(t.scene + " mean reward (SE)");
  std::vector<std::vector<std::string>> rows;
  const std::size_t sets = tasks_done.front().result.sets.size();
  for (std::size_t k = 0; k < sets; ++k) {
    std::vector<std::string> row = {k == 0 ? "0 (before learning)" : std::to_string(k)};
    for (const auto& t : tasks_done) {
      row.push_back(fixed(t.result.sets[k].mean, 2) + " (" + fixed(t.result.sets[k].standard_error, 2) + ")");
    }
    rows.push_back(row);
  }
  std::vector<std::string> zero = {"zero feedback"};
  for (const auto& t : tasks_done) {
    zero.push_back(fixed(t.result.zero_feedback_mean, 2) + " (" + fixed(t.result.zero_feedback_standard_error, 2) + ")");
  }
  rows.push_back(zero);
  s += tasks::markdown_table(header, rows) + "\n";
  // Which phase got the largest weights (thesis: the first on the elevated table, the second on the ramp).
  std::vector<std::vector<std::string>> wrows;
  const int k = skill.components(), ph = skill.phase_count();
  for (const auto& t : tasks_done) {
    std::vector<std::string> row = {t.scene};
    const std::vector<double> mag = tasks::mean_abs_weight_by_phase(skill, t.result.final_mean_over_runs);
    const int best = static_cast<int>(std::max_element(mag.begin(), mag.end()) - mag.begin());
    for (int p = 0; p < ph; ++p) row.push_back(fixed(mag[static_cast<std::size_t>(p)], 3));
    row.push_back("phase " + std::to_string(best));
    const bool elevated = t.scene.find("elevated") != std::string::npos;
    const bool ramp = t.scene.find("ramp") != std::string::npos;
    row.push_back(elevated ? "phase 0 (the first)" : ramp ? "phase 1 (the second)" : "-");
    wrows.push_back(row);
  }
  std::vector<std::string> wh = {"task"};
  for (int p = 0; p < ph; ++p) wh.push_back("mean abs weight, phase " + std::to_string(p));
  wh.push_back("largest (ours)");
  wh.push_back("largest (thesis)");
  s += "Learned weights (policy mean averaged over runs), mean magnitude per phase:\n\n" + tasks::markdown_table(wh, wrows) + "\n";
  // Magnitudes mislead: a weight without effect drifts with the exploration noise. A weight that
  // learning settled has the same sign in every run: |mean| > 2 standard errors over runs.
  const char* axis_name[] = {"x", "y", "z"};
  std::vector<std::vector<std::string>> srows;
  for (const auto& t : tasks_done) {
    int best = -1;
    double best_abs = 0.0, best_se = 0.0;
    int settled = 0;
    for (int i = 0; i < t.result.final_mean_over_runs.size(); ++i) {
      const double mean = t.result.final_mean_over_runs[i];
      const double se = t.result.final_standard_error[i];
      if (t.result.final_mean.size() < 2 || std::abs(mean) <= 2.0 * se) continue;
      ++settled;
      // The height (z, motion dimension 2) is what a higher or sloping table asks to correct.
      if (i / (ph * k) == 2 && std::abs(mean) > best_abs) {
        best = i;
        best_abs = std::abs(mean);
        best_se = se;
      }
    }
    std::vector<std::string> row = {t.scene, std::to_string(settled) + " of " + std::to_string(t.result.final_mean_over_runs.size())};
    if (best >= 0) {
      const int phase = best % ph, comp = (best / ph) % k, motion = best / (ph * k);
      row.push_back(std::string(motion < 3 ? axis_name[motion] : "?") + " on component " + std::to_string(comp) + ", phase " +
                    std::to_string(phase) + ": " + fixed(t.result.final_mean_over_runs[best], 2) + " +- " + fixed(best_se, 2));
    } else {
      row.push_back("none");
    }
    const bool elevated = t.scene.find("elevated") != std::string::npos;
    const bool ramp = t.scene.find("ramp") != std::string::npos;
    row.push_back(elevated ? "phase 0 (the first)" : ramp ? "phase 1 (the second)" : "-");
    srows.push_back(row);
  }
  s += "Weights learning settled (|mean| above 2 standard errors over runs) and the largest settled height (z) weight:\n\n" +
       tasks::markdown_table({"task", "settled weights", "largest settled z weight (ours)", "largest (thesis)"}, srows) + "\n";
  s += "Raw: `learning/learning_<scene>.json`, `learning/rewards_<scene>.csv`, learned skills `learning/skill_<scene>.json`.\n\n";
  return s;
}

struct AllOutcome {
  std::vector<tasks::PartTiming> parts;
  Json results;
  fs::path report;
};

constexpr const char* kAllCheckpointFormat = "tactus.reproduce-checkpoint";
constexpr const char* kAllCheckpointName = "reproduce.checkpoint.json";

// What `reproduce all` keeps between parts (DIR/reproduce.checkpoint.json, written atomically after
// every part and after every set of the learning): the finished parts' results, report sections
// and timings, and the learning's progress. `--resume DIR` continues from it.
struct AllCheckpoint {
  Json settings;
  std::string started;
  Json parts = Json::array();            // [{"key", "results", "section", "part", "wall_s", "cpu_s"}]
  Json learning_done = Json::array();    // learning part: results of the scenes finished
  std::optional<tasks::LearnState> learning_current;

  void save(const fs::path& dir) const {
    Json c;
    c["format"] = kAllCheckpointFormat;
    c["version"] = 1;
    c["settings"] = settings;
    c["started"] = started;
    c["parts"] = parts;
    c["learning_done"] = learning_done;
    if (learning_current) c["learning_current"] = tasks::learn_state_to_json(*learning_current);
    io::write_file_atomic(dir / kAllCheckpointName, c.dump() + "\n");
    tasks::checkpoint_written();
  }
};

AllCheckpoint load_all_checkpoint(const fs::path& dir, const Json& settings) {
  namespace jf = io::json_fields;
  const fs::path path = dir / kAllCheckpointName;
  if (!fs::exists(path)) {
    throw InputError("tactus-headless reproduce all: --resume " + dir.string() + ": no checkpoint " + path.string() +
                     " (the run finished, or never wrote one); run with --out to start afresh");
  }
  const Json c = jf::parse(io::read_file(path), path.string());
  jf::require_format(c, kAllCheckpointFormat, 1, path.string());
  const Json& had = jf::member(c, "settings", path.string());
  if (had != settings) {
    throw InputError("tactus-headless reproduce all: --resume " + dir.string() + ": the checkpoint was made with " + had.dump() +
                     ", this command has " + settings.dump() + "; give the killed run's --seed and --quick again");
  }
  AllCheckpoint k;
  k.settings = settings;
  k.started = jf::text(jf::member(c, "started", path.string()), path.string() + ": started");
  k.parts = jf::member(c, "parts", path.string());
  k.learning_done = jf::member(c, "learning_done", path.string());
  if (!k.parts.is_array() || !k.learning_done.is_array() || k.parts.size() > 4) {
    throw InputError(path.string() + ": parts and learning_done must be lists (at most 4 parts)");
  }
  if (c.contains("learning_current")) k.learning_current = tasks::learn_state_from_json(c.at("learning_current"), path.string() + ": learning_current");
  return k;
}

AllOutcome run_all(const AllConfig& c, std::uint64_t seed, const fs::path& dir, const std::string& command_line, bool resume) {
  const Json settings = {{"seed", seed}, {"quick", c.quick}};
  AllCheckpoint k = resume ? load_all_checkpoint(dir, settings) : AllCheckpoint{};
  make_dir(dir, "--out");
  const tasks::MachineInfo machine = tasks::machine_info();
  if (!resume) {
    k.settings = settings;
    k.started = now_utc();
  } else {
    progress("reproduce: resuming " + dir.string() + " after " + std::to_string(k.parts.size()) + " of 4 parts");
  }
  const std::string started = k.started;
  const tasks::PartClock total("total");
  const Rng master(seed);
  const auto part_seed = [&](std::uint64_t n) { return master.split(n).next_u64() >> 1; };
  AllOutcome out;
  Json results;
  results["seed"] = seed;
  results["quick"] = c.quick;
  std::vector<std::string> sections;
  double earlier_wall_s = 0.0, earlier_cpu_s = 0.0;  // of the parts a resumed run does not repeat
  for (const auto& p : k.parts) {
    results[p.at("key").get<std::string>()] = p.at("results");
    sections.push_back(p.at("section").get<std::string>());
    out.parts.push_back({p.at("part").get<std::string>(), p.at("wall_s").get<double>(), p.at("cpu_s").get<double>()});
    earlier_wall_s += out.parts.back().wall_s;
    earlier_cpu_s += out.parts.back().cpu_s;
  }
  const auto part_done = [&](const std::string& key, const std::string& section, const tasks::PartTiming& t) {
    sections.push_back(section);
    out.parts.push_back(t);
    k.parts.push_back({{"key", key}, {"results", results[key]}, {"section", section}, {"part", t.part}, {"wall_s", t.wall_s}, {"cpu_s", t.cpu_s}});
    k.learning_done = Json::array();
    k.learning_current.reset();
    k.save(dir);
  };
  const auto todo = [&](std::size_t part) { return k.parts.size() < part; };

  // 1. Localization tables.
  if (todo(1)) {
  progress("reproduce: 1/4 localization tables");
  tasks::PartClock clock1("localization tables (grasp datasets, PHOR / voting / ICP, loo and l10o)");
  const fs::path loc_dir = make_dir(dir / "localization", "--out");
  tasks::LocalizationReproductionOptions loc_options = c.localization;
  loc_options.seed = part_seed(1);
  loc_options.progress = progress;
  const auto tables = tasks::reproduce_localization_tables(loc_options, loc_dir);
  {
    const auto& table_rows = tables.result.rows;
    Json rows = Json::array();
    Eigen::MatrixXd csv(static_cast<Eigen::Index>(table_rows.size()), 6);
    for (std::size_t i = 0; i < table_rows.size(); ++i) {
      const auto& r = table_rows[i];
      rows.push_back({{"object", r.object}, {"method", loc::method_name(r.method)},
                      {"loo_position_cm", r.loo_position_cm}, {"loo_angle_deg", r.loo_angle_deg},
                      {"l10o_position_cm", r.l10o_position_cm}, {"l10o_angle_deg", r.l10o_angle_deg}});
      const auto obj = std::find(c.localization.objects.begin(), c.localization.objects.end(), r.object) - c.localization.objects.begin();
      csv.row(static_cast<Eigen::Index>(i)) << static_cast<double>(obj), static_cast<double>(r.method), r.loo_position_cm,
          r.loo_angle_deg, r.l10o_position_cm, r.l10o_angle_deg;
    }
    Json lj;
    lj["grasps_per_object"] = c.localization.grasps_per_object;
    lj["seed"] = loc_options.seed;
    lj["same_as"] = tasks::localization_reproduction_command(loc_options);
    lj["group_size"] = c.localization.group_size;
    lj["objects"] = c.localization.objects;
    lj["rows"] = rows;
    lj["source"] = "engine/tasks/localization_reproduction.hpp reproduce_localization (as reproduce localization)";
    io::write_file_atomic(loc_dir / "tables.json", lj.dump(1) + "\n");
    // Numeric CSV: object and method as indices into tables.json's "objects" and (phor 2, voting 0, icp 1).
    io::write_csv_atomic(loc_dir / "tables.csv",
                         {"object_index", "method_index", "loo_position_cm", "loo_angle_deg", "l10o_position_cm", "l10o_angle_deg"}, csv);
    results["localization"] = lj;
  }
  part_done("localization", localization_section(tables), clock1.stop());
  }

  // 2. Time series.
  if (todo(2)) {
  progress("reproduce: 2/4 time series (push / pull)");
  tasks::PartClock clock2("time series (grasp dataset, 2 x " + std::to_string(c.timeseries.actions.count) + " actions, DTW)");
  const auto ts = tasks::reproduce_timeseries(c.timeseries, part_seed(2), dir / "timeseries", progress);
  results["timeseries"] = timeseries_json(ts, dir / "timeseries");
  io::write_file_atomic(dir / "timeseries" / "summary.json", results["timeseries"].dump(1) + "\n");
  part_done("timeseries", timeseries_section(ts, c), clock2.stop());
  }

  // 3. Skill.
  const fs::path skill_dir = dir / "skill";
  if (todo(3)) {
  progress("reproduce: 3/4 demonstrations and skill");
  tasks::PartClock clock3("skill (" + std::to_string(c.demos) + " demonstrations, build, Fig. 3.1 / 3.2)");
  make_dir(skill_dir, "--out");
  const fs::path demo_dir = make_dir(skill_dir / "demos", "--out");
  const auto demo_scene = scene::load_scene(c.demo_scene);
  std::vector<io::Recording> demos;
  std::vector<std::string> names;
  const Rng demo_master(part_seed(3));
  for (int i = 0; i < c.demos; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "demo_%02d.jsonl", i);
    const fs::path path = demo_dir / name;
    tasks::record_scrape_demonstration(demo_scene, tasks::ScrapeScript{}, demo_master.split(static_cast<std::uint64_t>(i)).next_u64() >> 1, path);
    demos.push_back(io::read_recording(path));
    names.push_back(path.lexically_relative(dir).string());
  }
  tasks::SkillBuildOptions so = c.skill;
  so.seed = part_seed(4);
  tasks::SkillBuildReport build_report;
  const tasks::Skill skill = tasks::build_skill(demos, names, so, &build_report);
  io::save_skill(skill_dir / "skill.json", skill);
  report::write_component_figure(skill_dir / "fig3_1.png", skill, build_report);
  report::write_phase_figure(skill_dir / "fig3_2.png", skill, build_report);
  {
    Json sj;
    sj["demonstrations"] = c.demos;
    sj["frames"] = build_report.clusters.size();
    sj["components"] = skill.components();
    const Eigen::VectorXd evr = skill.pca.explained_variance_ratio();
    sj["explained_variance_ratio"] = std::vector<double>(evr.data(), evr.data() + skill.components());
    sj["phase_boundaries_normalized"] = skill.phase_summary.boundaries_normalized;
    sj["feedback_weights"] = skill.feedback_size();
    results["skill"] = sj;
  }
  part_done("skill", skill_section(skill, build_report, c), clock3.stop());
  }

  // 4. Learning on both altered scenes. The skill is read back from the file part 3 saved (the
  // same numbers: a skill file holds every bit the learning uses).
  if (todo(4)) {
  const tasks::Skill skill = io::load_skill(skill_dir / "skill.json");
  progress("reproduce: 4/4 learning (REPS)");
  tasks::PartClock clock4("learning (" + std::to_string(c.learn_scenes.size()) + " tasks x " + std::to_string(c.learn.runs) +
                          " runs x " + std::to_string(c.learn.updates + 1) + " sets x " + std::to_string(c.learn.episodes) +
                          " episodes, plus baselines)");
  const fs::path learn_dir = make_dir(dir / "learning", "--out");
  std::vector<LearnedTask> learned;
  std::vector<report::LearningCurve> curves;
  Json lj = Json::array();
  const std::optional<tasks::LearnState> resume_state = k.learning_current;
  const std::size_t finished_before = k.learning_done.size();  // scenes the checkpoint had finished
  for (std::size_t t = 0; t < c.learn_scenes.size(); ++t) {
    const auto scene = scene::load_scene(c.learn_scenes[t]);
    const int total_sets = c.learn.updates + 1;
    tasks::LearnResult r;
    if (t < finished_before) {
      r = tasks::learn_result_from_json(k.learning_done[t], std::string(kAllCheckpointName) + ": learning_done");
    } else {
      tasks::LearnOptions lo = c.learn;
      if (t == finished_before && resume_state) lo.resume = &*resume_state;
      lo.on_checkpoint = [&](const tasks::LearnState& st) {
        k.learning_current = st;
        k.save(dir);
      };
      r = tasks::learn_feedback(skill, scene, lo, part_seed(10 + t), [&](int run, int set, const tasks::SetStats& s) {
        progress("learn " + scene.name + ": run " + std::to_string(run + 1) + "/" + std::to_string(c.learn.runs) + ", set " +
                 std::to_string(set) + "/" + std::to_string(total_sets - 1) + ": mean reward " + fixed(s.run_mean.back(), 3));
      });
      k.learning_done.push_back(tasks::learn_result_to_json(r));
      k.learning_current.reset();
      k.save(dir);
    }
    Json j = learning_json(scene.name, skill, r);
    io::write_file_atomic(learn_dir / ("learning_" + scene.name + ".json"), j.dump(1) + "\n");
    Eigen::MatrixXd table(static_cast<Eigen::Index>(r.sets.size()), 3 + c.learn.runs);
    std::vector<std::string> header = {"set", "mean_reward", "standard_error"};
    for (int n = 0; n < c.learn.runs; ++n) header.push_back("run_" + std::to_string(n));
    for (std::size_t s = 0; s < r.sets.size(); ++s) {
      const auto row = static_cast<Eigen::Index>(s);
      table(row, 0) = r.sets[s].set;
      table(row, 1) = r.sets[s].mean;
      table(row, 2) = r.sets[s].standard_error;
      for (int n = 0; n < c.learn.runs; ++n) table(row, 3 + n) = r.sets[s].run_mean[static_cast<std::size_t>(n)];
    }
    io::write_csv_atomic(learn_dir / ("rewards_" + scene.name + ".csv"), header, table);
    tasks::Skill with_weights = skill;
    with_weights.feedback_theta = r.final_mean_over_runs;
    io::save_skill(learn_dir / ("skill_" + scene.name + ".json"), with_weights);
    lj.push_back(j);
    curves.push_back({scene.name, r});
    learned.push_back({scene.name, std::move(r)});
  }
  report::write_reward_figure(learn_dir / "fig4_4.png", curves);
  results["learning"] = {{"updates", c.learn.updates}, {"episodes", c.learn.episodes}, {"runs", c.learn.runs},
                         {"initial_sigma", c.learn.initial_sigma}, {"epsilon", c.learn.epsilon}, {"tasks", lj}};
  part_done("learning", learning_section(learned, skill, c), clock4.stop());
  }
  tasks::PartTiming all = total.stop();
  all.wall_s += earlier_wall_s;
  all.cpu_s += earlier_cpu_s;
  const tasks::MachineInfo machine_end = tasks::machine_info();

  // Results (deterministic for a seed) and timing (this run's machine and clock) apart.
  io::write_file_atomic(dir / "results.json", results.dump(1) + "\n");
  Json timing;
  timing["machine"] = {{"cpu_model", machine.cpu_model}, {"cores", machine.cores}, {"system", machine.system},
                       {"load_average_start", machine.load_average}, {"load_average_end", machine_end.load_average}};
  timing["threads"] = c.threads;
  timing["started"] = started;
  timing["resumed"] = resume;
  Json parts = Json::array();
  for (const auto& p : out.parts) parts.push_back({{"part", p.part}, {"wall_s", p.wall_s}, {"cpu_s", p.cpu_s}});
  timing["parts"] = parts;
  timing["total"] = {{"wall_s", all.wall_s}, {"cpu_s", all.cpu_s}};
  io::write_file_atomic(dir / "timing.json", timing.dump(1) + "\n");

  // The report.
  std::string md = "# Tactus: reproduction of the thesis\n\n";
  md += "Produced by `" + command_line + "` on " + started + (c.quick ? " with **--quick** (tiny counts: a smoke test, "
        "the numbers mean nothing)" : "") + ". The thesis's numbers are in parentheses or in their own column; all of "
        "ours come from the simulator (docs/reproduction.md). Same seed, same files, except this report's times and "
        "`timing.json`.\n\n";
  md += "## Machine and time\n\n";
  md += tasks::markdown_table({"machine", ""}, {{"CPU", machine.cpu_model},
                                         {"cores (threads used)", std::to_string(machine.cores) + " (" + std::to_string(c.threads) + ")"},
                                         {"system", machine.system},
                                         {"load average at start / end (other work on the machine)",
                                          machine.load_average + " / " + machine_end.load_average}}, false) + "\n";
  std::vector<std::vector<std::string>> trows;
  for (const auto& p : out.parts) trows.push_back({p.part, fixed(p.wall_s, 1), fixed(p.cpu_s, 1)});
  trows.push_back({"**total**", "**" + fixed(all.wall_s, 1) + "**", "**" + fixed(all.cpu_s, 1) + "**"});
  md += tasks::markdown_table({"part", "wall (s)", "CPU, all threads (s)"}, trows) + "\n";
  for (const auto& section : sections) md += section;
  md += "## Files\n\n`results.json` (every number above), `timing.json` (machine, time per part), and per part the "
        "folders `localization/`, `timeseries/`, `skill/`, `learning/` with the raw CSV / JSON / JSON Lines and the "
        "figures.\n";
  out.report = dir / "report.md";
  io::write_file_atomic(out.report, md);
  std::error_code ec;
  fs::remove(dir / kAllCheckpointName, ec);  // finished: nothing to resume
  out.results = results;
  return out;
}

}  // namespace

Command reproduce_timeseries_command() {
  CommandSpec spec{
      "reproduce timeseries",
      "the time-series experiment (thesis 4.3, Fig. 4.3): push and pull actions, DTW similarity, separation",
      "Collects a grasp dataset of the object and fits a voting model on it, records --count pushes and\n"
      "--count pulls (tactus-headless actions), localizes each series on its first image, aligns it,\n"
      "subtracts the first image, standardizes the cells and computes the DTW kernel similarity of every\n"
      "pair. Writes DIR/similarity.csv (cosine-normalized), dtw_raw.csv, series.csv, fig4_3.png,\n"
      "summary.json, the dataset and the recordings, and reports leave-one-out 1-NN accuracy and the mean\n"
      "similarity within and between actions (docs/timeseries.md).",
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
            const fs::path dir = args.text("--out");
            if (args.has("--actions") && args.has("--count")) {
              throw InputError(args.prefix() + ": --count and --actions exclude each other (--actions analyses existing recordings)");
            }
            if (args.has("--grasps") && args.choice_or("--localization", {"voting", "true-pose"}, "voting") == "true-pose") {
              throw InputError(args.prefix() + ": --grasps needs --localization voting (true-pose uses no grasp dataset)");
            }
            if (args.has("--no-angle-prior") && args.choice_or("--localization", {"voting", "true-pose"}, "voting") == "true-pose") {
              throw InputError(args.prefix() + ": --no-angle-prior needs --localization voting");
            }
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
            const tasks::PartClock clock("timeseries");
            const auto rep = tasks::reproduce_timeseries(o, args.seed(), dir, [](const std::string& s) { progress(s); });
            Json j;
            j["out"] = dir.string();
            j["object"] = o.object;
            j["window_frames"] = o.analysis.window_frames;
            const Json t = timeseries_json(rep, dir);
            io::write_file_atomic(dir / "summary.json", t.dump(1) + "\n");
            for (auto it = t.begin(); it != t.end(); ++it) j[it.key()] = it.value();
            const tasks::PartTiming took = clock.stop();
            j["seconds"] = {{"grasps", rep.grasps_s}, {"actions", rep.actions_s}, {"analysis", rep.analysis_s},
                            {"total_wall", took.wall_s}, {"total_cpu", took.cpu_s}};
            print_result(j, args.has("--json"));
            return 0;
          }};
}

Command reproduce_all_command() {
  CommandSpec spec{
      "reproduce all",
      "run every experiment of the thesis and write one report (DIR/report.md) with figures, tables and raw data",
      "Runs, in order: the localization tables (Tables 4.1 / 4.2: grasp datasets of five tools, PHOR,\n"
      "voting and ICP, leave-one-out and leave-ten-out), the time-series experiment (Fig. 4.3: 30 pushes\n"
      "and 30 pulls of the screwdriver, DTW similarity, 1-NN accuracy), the scraping skill from scripted\n"
      "demonstrations (Fig. 3.1 / 3.2) and learning its tactile feedback with REPS on the elevated table\n"
      "and on the ramp, 3 runs each (Fig. 4.4). DIR/report.md puts the thesis's numbers beside ours and\n"
      "lists the machine and the time of every part; results.json and timing.json hold the numbers;\n"
      "DIR/localization, timeseries, skill and learning the raw files (docs/reproduction.md).\n"
      "--quick uses tiny counts (2 tools x 8 grasps with a 2-fold spread calibration, 3 + 3 actions,\n"
      "2 demonstrations, 1 run of 1 update of 2 episodes) to check that everything runs; its numbers mean\n"
      "nothing.\n"
      "After every part and every learning set it checkpoints to DIR/reproduce.checkpoint.json (atomically;\n"
      "removed at the end): a killed run continues with --resume DIR and ends with the same result files.",
      {{"--out", "DIR", "folder for the report and every result (created if missing)"},
       {"--resume", "DIR", "continue the killed run whose --out was DIR from its checkpoint (same --seed and --quick)"},
       {"--quick", "", "tiny counts, for a smoke test of the whole pipeline (a minute or so)"},
       {"--threads", "T", "worker threads, 1 .. 256 (default: the machine's cores)"},
       {"--seed", "N", "seed of every random choice (default 0)"},
       {"--json", "", "print one JSON object"}}};
  return {spec, [](const Args& args) {
            const bool resume = args.has("--resume");
            if (resume && args.has("--out") && fs::path(args.text("--out")).lexically_normal() != fs::path(args.text("--resume")).lexically_normal()) {
              throw InputError("tactus-headless reproduce all: --resume " + args.text("--resume") + " continues the run whose --out was " +
                               args.text("--resume") + "; --out " + args.text("--out") + " names another folder");
            }
            const fs::path dir = resume ? args.text("--resume") : args.text("--out");
            const int threads = static_cast<int>(args.integer_or("--threads", default_threads(), 1, 256));
            const bool quick = args.has("--quick");
            const AllConfig c = make_config(quick, threads);
            std::string cmd = "tactus-headless reproduce all --out " + dir.string() + " --seed " + std::to_string(args.seed());
            if (quick) cmd += " --quick";
            if (args.has("--threads")) cmd += " --threads " + std::to_string(threads);
            const AllOutcome o = run_all(c, args.seed(), dir, cmd, resume);
            Json j;
            j["report"] = o.report.string();
            j["quick"] = quick;
            Json parts = Json::array();
            double total = 0;
            for (const auto& p : o.parts) {
              parts.push_back({{"part", p.part}, {"wall_s", p.wall_s}, {"cpu_s", p.cpu_s}});
              total += p.wall_s;
            }
            j["parts"] = parts;
            j["wall_s"] = total;
            const auto& ts = o.results["timeseries"];
            j["timeseries"] = {{"loo_1nn_accuracy", ts["loo_1nn_accuracy"]},
                               {"within_action_mean_similarity", ts["within_action_mean_similarity"]},
                               {"between_action_mean_similarity", ts["between_action_mean_similarity"]}};
            print_result(j, args.has("--json"));
            return 0;
          }};
}

}  // namespace tactus::cli
