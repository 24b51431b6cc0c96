#include "engine/tasks/localization_reproduction.hpp"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <exception>
#include <map>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "algorithms/common/angles.hpp"
#include "algorithms/common/error.hpp"
#include "algorithms/common/rng.hpp"
#include "algorithms/localization/pose_error.hpp"
#include "engine/io/atomic_file.hpp"
#include "engine/io/plot_png.hpp"
#include "engine/scene/object_model.hpp"
#include "engine/scene/scene_spec.hpp"
#include "engine/tasks/grasp_collection.hpp"

namespace tactus::tasks {

namespace loc = localization;

namespace {

constexpr double kCmPerM = 100.0;

// Thesis Tables 4.1 and 4.2: {PHOR pos, PHOR angle, voting pos, voting angle, ICP pos, ICP angle}.
struct ThesisRow {
  const char* object;
  double loo[6];
  double l10o[6];
};
constexpr ThesisRow kThesis[] = {
    {"hammer", {4.09, 22.54, 1.37, 11.83, 2.19, 21.89}, {1.55, 9.24, 0.66, 9.15, 1.80, 9.89}},
    {"screwdriver", {4.55, 23.13, 1.56, 10.27, 3.21, 30.76}, {1.54, 9.63, 0.55, 10.20, 2.44, 14.25}},
    {"tape", {3.52, 16.79, 2.12, 12.91, 2.25, 26.27}, {1.49, 6.97, 0.60, 8.71, 1.49, 10.08}},
    {"saw", {3.94, 22.44, 2.19, 6.65, 2.99, 26.81}, {1.91, 16.78, 1.55, 2.94, 1.51, 12.89}},
    {"spatula", {4.74, 29.96, 2.96, 22.67, 3.11, 28.51}, {2.09, 17.61, 1.80, 21.69, 2.35, 16.64}},
};
// The thesis's printed averages (over its five tools).
constexpr double kThesisAverageLoo[6] = {4.17, 22.97, 2.04, 12.87, 2.75, 26.85};
constexpr double kThesisAverageL10o[6] = {1.72, 12.05, 0.90, 10.54, 1.92, 12.75};

int thesis_column(loc::Method m) {
  switch (m) {
    case loc::Method::kPhor: return 0;
    case loc::Method::kVoting: return 2;
    case loc::Method::kIcp: return 4;
  }
  return 0;
}

std::string display_name(const std::string& object) {
  if (object == "tape") return "Roll of tape";
  if (object.empty()) return object;
  std::string s = object;
  s[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(s[0])));
  return s;
}

std::string method_title(loc::Method m) {
  switch (m) {
    case loc::Method::kPhor: return "PHOR";
    case loc::Method::kVoting: return "Voting";
    case loc::Method::kIcp: return "ICP";
  }
  return "?";
}

std::string fixed(double v, int decimals = 2) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

// Runs tasks[0..n) on `threads` workers; every task writes only its own results. The first
// exception (by task index) is rethrown after all workers stopped.
void run_parallel(std::vector<std::function<void()>>& tasks, int threads) {
  std::vector<std::exception_ptr> errors(tasks.size());
  std::atomic<std::size_t> next{0};
  const auto work = [&] {
    for (std::size_t i = next++; i < tasks.size(); i = next++) {
      try {
        tasks[i]();
      } catch (...) {
        errors[i] = std::current_exception();
      }
    }
  };
  const int n = std::max(1, std::min<int>(threads, static_cast<int>(tasks.size())));
  std::vector<std::thread> pool;
  for (int t = 1; t < n; ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  for (auto& e : errors) {
    if (e) std::rethrow_exception(e);
  }
}

const LocalizationEvaluation& evaluation(const LocalizationReproductionObject& o, std::size_t method, CrossValidation cv,
                                        bool evidence = false) {
  if (evidence) return cv == CrossValidation::kLeaveOneOut ? o.loo_evidence[method] : o.l10o_evidence[method];
  return cv == CrossValidation::kLeaveOneOut ? o.loo[method] : o.l10o[method];
}

struct Cell {
  double position_cm = 0.0, angle_deg = 0.0;
};

// The thesis's average over the objects of this run that it has (its printed average when all five).
std::optional<Cell> thesis_average(const LocalizationReproduction& r, loc::Method m, CrossValidation cv) {
  int n = 0;
  Cell sum;
  for (const auto& o : r.objects) {
    const auto t = thesis_localization_figure(o.object, m, cv);
    if (!t) return std::nullopt;  // an object the thesis did not use: no comparable average
    sum.position_cm += t->position_cm;
    sum.angle_deg += t->angle_deg;
    ++n;
  }
  if (n == 0) return std::nullopt;
  // Objects are distinct (reproduce_localization checks), so five known ones are the thesis's five.
  if (n == 5) {
    const double* a = cv == CrossValidation::kLeaveOneOut ? kThesisAverageLoo : kThesisAverageL10o;
    return Cell{a[thesis_column(m)], a[thesis_column(m) + 1]};
  }
  return Cell{sum.position_cm / n, sum.angle_deg / n};
}

Cell our_average(const LocalizationReproduction& r, std::size_t method, CrossValidation cv, bool evidence) {
  Cell c;
  for (const auto& o : r.objects) {
    c.position_cm += evaluation(o, method, cv, evidence).mean_position_error_cm;
    c.angle_deg += evaluation(o, method, cv, evidence).mean_angle_error_deg;
  }
  const double n = static_cast<double>(std::max<std::size_t>(1, r.objects.size()));
  return {c.position_cm / n, c.angle_deg / n};
}

std::string with_thesis(double ours, std::optional<double> thesis) {
  return fixed(ours) + (thesis ? " (" + fixed(*thesis) + ")" : " (-)");
}

// ------------------------------------------------------------------ Fig. 2.3 analogue

struct CloudPanel {
  std::string object;
  std::vector<double> model_x, model_y, icp_x, icp_y, true_x, true_y;
  double position_error_cm = 0.0, angle_error_deg = 0.0;
  int held_out = 0;
};

CloudPanel aligned_clouds(const LocalizationReproductionObject& o, const LocalizationSetup& base) {
  CloudPanel p;
  p.object = o.object;
  const auto& d = o.data;
  const int n = static_cast<int>(d.grasps.size());
  LocalizationSetup setup = base;
  setup.method = loc::Method::kIcp;
  // The held-out grasp: the first with the most observations (a clear picture, as in the thesis).
  int best = 0;
  std::size_t most = 0;
  for (int i = 0; i < n; ++i) {
    const auto obs = grasp_observations(d.grasps[static_cast<std::size_t>(i)], setup);
    if (obs.size() > most) {
      most = obs.size();
      best = i;
    }
  }
  p.held_out = d.grasps[static_cast<std::size_t>(best)].index;
  std::vector<int> others;
  for (int i = 0; i < n; ++i) {
    if (i != best) others.push_back(i);
  }
  const auto train = training_grasps(d, others, setup);
  const loc::IcpModel model = loc::fit_icp(train, setup.params.icp);
  for (Eigen::Index j = 0; j < model.points_m.cols(); ++j) {
    p.model_x.push_back(kCmPerM * model.points_m(0, j));
    p.model_y.push_back(kCmPerM * model.points_m(1, j));
  }
  const auto held = training_grasps(d, {best}, setup).front();
  const loc::PoseEstimate est = loc::infer_icp(model, {{held.observations, Se2::identity()}});
  const Se2 truth_to_object = held.object_pose.inverse();
  const Se2 icp_to_object = est.valid ? est.pose.inverse() : truth_to_object;
  for (const auto& ob : held.observations) {
    const Eigen::Vector2d a = icp_to_object.apply(ob.position_m), t = truth_to_object.apply(ob.position_m);
    p.icp_x.push_back(kCmPerM * a.x());
    p.icp_y.push_back(kCmPerM * a.y());
    p.true_x.push_back(kCmPerM * t.x());
    p.true_y.push_back(kCmPerM * t.y());
  }
  if (est.valid) {
    const loc::PoseError e = loc::pose_error(est.pose, held.object_pose, deg_to_rad(d.symmetry_deg));
    p.position_error_cm = kCmPerM * e.position_m;
    p.angle_error_deg = rad_to_deg(e.angle_rad);
  }
  return p;
}

}  // namespace

bool has_new_evidence(const LocalizationReproductionOptions& o) {
  return o.frames_per_grasp > 1 || o.regrasp_cm.has_value() || o.phases;
}

std::uint64_t reproduction_object_seed(std::uint64_t seed, int position) {
  return Rng(seed).split(static_cast<std::uint64_t>(position)).next_u64() >> 1;  // < 2^63 (CLI range)
}

std::optional<ThesisLocalizationFigure> thesis_localization_figure(const std::string& object, loc::Method method,
                                                                   CrossValidation cv) {
  for (const auto& row : kThesis) {
    if (object != row.object) continue;
    const double* v = cv == CrossValidation::kLeaveOneOut ? row.loo : row.l10o;
    return ThesisLocalizationFigure{v[thesis_column(method)], v[thesis_column(method) + 1]};
  }
  return std::nullopt;
}

LocalizationReproduction reproduce_localization(const LocalizationReproductionOptions& options) {
  if (options.objects.empty()) throw InputError("reproduce localization: no objects");
  if (options.methods.empty()) throw InputError("reproduce localization: no methods");
  if (options.grasps_per_object < 2) {
    throw InputError("reproduce localization: at least 2 grasps per object are needed, got " +
                     std::to_string(options.grasps_per_object));
  }
  if (options.group_size < 1 || options.group_size >= options.grasps_per_object) {
    throw InputError("reproduce localization: the group size must be 1 .. grasps - 1 (" +
                     std::to_string(options.grasps_per_object - 1) + "), got " + std::to_string(options.group_size));
  }
  for (std::size_t i = 0; i < options.objects.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (options.objects[i] == options.objects[j]) {
        throw InputError("reproduce localization: object '" + options.objects[i] + "' is listed twice");
      }
    }
  }
  LocalizationReproduction r;
  r.options = options;
  r.options.progress = nullptr;
  std::mutex progress_mutex;
  const auto say = [&](const std::string& line) {
    if (!options.progress) return;
    std::lock_guard<std::mutex> lock(progress_mutex);
    options.progress(line);
  };
  const int threads = options.threads > 0 ? options.threads
                                          : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  // Loading first, in the caller's thread, so a bad name fails before any simulation.
  const scene::SceneSpec base = scene::load_scene(options.scene);
  std::vector<scene::ObjectModel> models;
  for (const auto& name : options.objects) models.push_back(scene::load_object(name));

  const std::size_t n_obj = models.size(), n_m = options.methods.size();
  r.objects.resize(n_obj);
  std::vector<std::function<void()>> collect;
  for (std::size_t i = 0; i < n_obj; ++i) {
    collect.emplace_back([&, i] {
      GraspCollectionOptions c;
      c.count = options.grasps_per_object;
      c.grip_force_n = options.grip_force_n;
      c.frames = options.frames_per_grasp;
      c.phases = options.phases;
      const auto& ro = options.regrasp_objects;
      if (std::find(ro.begin(), ro.end(), options.objects[i]) != ro.end()) c.regrasp_cm = options.regrasp_cm;
      auto& o = r.objects[i];
      o.object = models[i].name;
      o.data = collect_grasps(base, models[i], c, reproduction_object_seed(options.seed, static_cast<int>(i)));
      o.loo.resize(n_m);
      o.l10o.resize(n_m);
      if (has_new_evidence(options)) {
        o.loo_evidence.resize(n_m);
        o.l10o_evidence.resize(n_m);
      }
      say("reproduce localization: " + std::to_string(c.count) + " grasps of " + o.object + " collected");
    });
  }
  run_parallel(collect, threads);

  // Evaluations: the slowest first (PHOR loo), so the workers finish together.
  struct Job {
    std::size_t object, method;
    CrossValidation cv;
    int cost;
    bool evidence;
  };
  std::vector<Job> jobs;
  for (int pass = 0; pass < (has_new_evidence(options) ? 2 : 1); ++pass) {
    for (std::size_t i = 0; i < n_obj; ++i) {
      for (std::size_t m = 0; m < n_m; ++m) {
        const int weight = options.methods[m] == loc::Method::kPhor ? 100 : options.methods[m] == loc::Method::kIcp ? 10 : 1;
        jobs.push_back({i, m, CrossValidation::kLeaveOneOut, weight * options.grasps_per_object, pass == 1});
        jobs.push_back({i, m, CrossValidation::kLeaveGroupOut, weight * (options.grasps_per_object / options.group_size + 1),
                        pass == 1});
      }
    }
  }
  std::stable_sort(jobs.begin(), jobs.end(), [](const Job& a, const Job& b) { return a.cost > b.cost; });
  std::vector<std::function<void()>> evaluate;
  for (const Job& j : jobs) {
    evaluate.emplace_back([&, j] {
      LocalizationSetup setup = j.evidence ? options.evidence_setup : options.setup;
      if (j.evidence) {  // the method parameters are the thesis protocol's; only the evidence differs
        setup.params = options.setup.params;
        setup.features = options.setup.features;
        // --phases asks for the closing, settling and lift frames to vote too (the library's
        // fuse_phases default is rest only).
        if (options.phases) {
          setup.fuse_phases = {io::FramePhase::kClosing, io::FramePhase::kSettling, io::FramePhase::kRest,
                               io::FramePhase::kLift};
        }
      }
      setup.method = options.methods[j.method];
      setup.seed = options.seed;
      auto& o = r.objects[j.object];
      auto& slot = j.cv == CrossValidation::kLeaveOneOut ? (j.evidence ? o.loo_evidence : o.loo)[j.method]
                                                         : (j.evidence ? o.l10o_evidence : o.l10o)[j.method];
      slot = evaluate_localization(o.data, setup, j.cv, options.group_size);
      say("reproduce localization: " + o.object + " " + loc::method_name(setup.method) + " " + (j.evidence ? "(new evidence) " : "") +
          cross_validation_name(j.cv) + ": " + fixed(slot.mean_position_error_cm) + " cm, " +
          fixed(slot.mean_angle_error_deg) + " deg");
    });
  }
  run_parallel(evaluate, threads);

  for (const auto& o : r.objects) {
    for (std::size_t m = 0; m < n_m; ++m) {
      LocalizationTableRow row;
      row.object = o.object;
      row.method = options.methods[m];
      row.loo_position_cm = o.loo[m].mean_position_error_cm;
      row.loo_angle_deg = o.loo[m].mean_angle_error_deg;
      row.l10o_position_cm = o.l10o[m].mean_position_error_cm;
      row.l10o_angle_deg = o.l10o[m].mean_angle_error_deg;
      r.rows.push_back(row);
    }
  }
  return r;
}

std::string localization_table_markdown(const LocalizationReproduction& r, CrossValidation cv, bool evidence) {
  if (evidence && !has_new_evidence(r.options)) throw std::logic_error("localization tables: no new evidence in this run");
  const bool loo = cv == CrossValidation::kLeaveOneOut;
  const auto& o = r.options;
  std::ostringstream s;
  s << "Table " << (loo ? "4.1" : "4.2") << (evidence ? " with new evidence" : "") << " (simulated): mean absolute errors of pose estimation with "
    << (loo ? "leave-one-out" : "leave-" + std::to_string(o.group_size) + "-out") << " cross-validation of "
    << o.grasps_per_object << " grasps per object. Position: cm, angle: degree. Each cell: ours (thesis).\n\n";
  s << "| Object |";
  for (auto m : o.methods) s << " " << method_title(m) << " pos. | " << method_title(m) << " angle |";
  s << "\n|---|";
  for (std::size_t m = 0; m < o.methods.size(); ++m) s << "---|---|";
  s << "\n";
  for (const auto& obj : r.objects) {
    s << "| " << display_name(obj.object) << " |";
    for (std::size_t m = 0; m < o.methods.size(); ++m) {
      const auto& ev = evaluation(obj, m, cv, evidence);
      const auto t = thesis_localization_figure(obj.object, o.methods[m], cv);
      s << " " << with_thesis(ev.mean_position_error_cm, t ? std::optional(t->position_cm) : std::nullopt) << " | "
        << with_thesis(ev.mean_angle_error_deg, t ? std::optional(t->angle_deg) : std::nullopt) << " |";
    }
    s << "\n";
  }
  s << "| **Average** |";
  for (std::size_t m = 0; m < o.methods.size(); ++m) {
    const Cell ours = our_average(r, m, cv, evidence);
    const auto t = thesis_average(r, o.methods[m], cv);
    s << " **" << with_thesis(ours.position_cm, t ? std::optional(t->position_cm) : std::nullopt) << "** | **"
      << with_thesis(ours.angle_deg, t ? std::optional(t->angle_deg) : std::nullopt) << "** |";
  }
  s << "\n\n";
  s << "Ours: simulated grasps (`" << localization_reproduction_command(o) << "`), grip force "
    << fixed(o.grip_force_n, 1) << " N for every grasp, scene `" << o.scene << "`, threshold "
    << fixed(o.setup.features.threshold_kpa, 1) << " kPa";
  if (o.setup.params.voting.prior.from_training) {
    s << ", reachable-angle prior on (margin " << fixed(rad_to_deg(o.setup.params.voting.prior.margin_rad), 0)
      << " degrees, gaps up to " << fixed(rad_to_deg(o.setup.params.voting.prior.fill_gap_rad), 0) << " degrees filled)";
  }
  s << ". Thesis: 40 real grasps per tool (section 4.2.2).";
  if (evidence) {
    s << " New evidence: " << o.frames_per_grasp << " frame(s) per grasp at rest, each voting on its own";
    if (o.phases) {
      s << ", and every frame of the closing, the settling and a " << fixed(GraspCollectionOptions{}.lift_mm, 0)
        << " mm lift, their votes weighted by their pressure";
    }
    if (o.regrasp_cm) {
      s << ", and for";
      for (const auto& name : o.regrasp_objects) s << " " << name;
      s << " a re-grasp " << fixed(*o.regrasp_cm, 1)
        << " cm further along the handle, its frames mapped into the first hand plane by the commanded hand motion (not "
           "the true one)";
    }
    s << "; models from the mean frame of each grasp (and re-grasp, at its own true pose).";
  }
  if (!loo) {
    s << " Each group's grasps are mapped into the first one's hand plane by their known relative poses, as "
         "if one pose were observed " << o.group_size << " times.";
  }
  s << "\n";
  // Failures: trials without a single observation, scored at the hand origin.
  std::vector<std::string> failed;
  for (const auto& obj : r.objects) {
    const auto& ev = evaluation(obj, 0, cv, evidence);
    if (ev.failed > 0) {
      failed.push_back(display_name(obj.object) + " " + std::to_string(ev.failed) + " of " +
                       std::to_string(ev.trials.size()));
    }
  }
  if (!failed.empty()) {
    s << "\n" << (loo ? "Grasps" : "Groups") << " without a single observation (scored at the hand origin, angle 0): ";
    for (std::size_t i = 0; i < failed.size(); ++i) s << (i ? ", " : "") << failed[i];
    s << ".\n";
  }
  return s.str();
}

std::string localization_table_csv(const LocalizationReproduction& r, CrossValidation cv, bool evidence) {
  if (evidence && !has_new_evidence(r.options)) throw std::logic_error("localization tables: no new evidence in this run");
  const auto& o = r.options;
  std::ostringstream s;
  const auto num = [](double v) { return fixed(v, 4); };
  s << "object,method,cv,position_cm,angle_deg,failed,trials,thesis_position_cm,thesis_angle_deg\n";
  for (const auto& obj : r.objects) {
    for (std::size_t m = 0; m < o.methods.size(); ++m) {
      const auto& ev = evaluation(obj, m, cv, evidence);
      const auto t = thesis_localization_figure(obj.object, o.methods[m], cv);
      s << obj.object << "," << loc::method_name(o.methods[m]) << "," << cross_validation_name(cv) << ","
        << num(ev.mean_position_error_cm) << "," << num(ev.mean_angle_error_deg) << "," << ev.failed << ","
        << ev.trials.size() << "," << (t ? num(t->position_cm) : "") << "," << (t ? num(t->angle_deg) : "") << "\n";
    }
  }
  for (std::size_t m = 0; m < o.methods.size(); ++m) {
    const Cell ours = our_average(r, m, cv, evidence);
    const auto t = thesis_average(r, o.methods[m], cv);
    int failed = 0;
    std::size_t trials = 0;
    for (const auto& obj : r.objects) {
      failed += evaluation(obj, m, cv, evidence).failed;
      trials += evaluation(obj, m, cv, evidence).trials.size();
    }
    s << "average," << loc::method_name(o.methods[m]) << "," << cross_validation_name(cv) << "," << num(ours.position_cm)
      << "," << num(ours.angle_deg) << "," << failed << "," << trials << "," << (t ? num(t->position_cm) : "") << ","
      << (t ? num(t->angle_deg) : "") << "\n";
  }
  return s.str();
}

namespace {

struct CalibrationLine {
  std::string object, method, cv, protocol;
  UncertaintyCalibration calibrated, raw;
};

// Counts of two calibrations pooled (means weighted by trials).
UncertaintyCalibration pooled(const UncertaintyCalibration& a, const UncertaintyCalibration& b) {
  UncertaintyCalibration c;
  c.trials = a.trials + b.trials;
  c.x_1sd = a.x_1sd + b.x_1sd;
  c.x_2sd = a.x_2sd + b.x_2sd;
  c.x_3sd = a.x_3sd + b.x_3sd;
  c.y_1sd = a.y_1sd + b.y_1sd;
  c.y_2sd = a.y_2sd + b.y_2sd;
  c.y_3sd = a.y_3sd + b.y_3sd;
  c.angle_1sd = a.angle_1sd + b.angle_1sd;
  c.angle_2sd = a.angle_2sd + b.angle_2sd;
  c.angle_3sd = a.angle_3sd + b.angle_3sd;
  c.position_1sd = a.position_1sd + b.position_1sd;
  c.position_2sd = a.position_2sd + b.position_2sd;
  c.position_3sd = a.position_3sd + b.position_3sd;
  const auto mean = [&](double x, double y) {
    return c.trials > 0 ? (x * a.trials + y * b.trials) / c.trials : 0.0;
  };
  c.mean_sd_x_cm = mean(a.mean_sd_x_cm, b.mean_sd_x_cm);
  c.mean_sd_y_cm = mean(a.mean_sd_y_cm, b.mean_sd_y_cm);
  c.mean_sd_angle_deg = mean(a.mean_sd_angle_deg, b.mean_sd_angle_deg);
  c.mean_weight = mean(a.mean_weight, b.mean_weight);
  c.mean_position_scale = mean(a.mean_position_scale, b.mean_position_scale);
  c.mean_angle_scale = mean(a.mean_angle_scale, b.mean_angle_scale);
  return c;
}

// Every object, method, scheme and protocol, then per method, scheme and protocol all objects
// pooled ("all").
std::vector<CalibrationLine> calibration_lines(const LocalizationReproduction& r) {
  std::vector<CalibrationLine> out, all;
  const bool ev = has_new_evidence(r.options);
  for (const auto& obj : r.objects) {
    std::size_t k = 0;
    for (std::size_t m = 0; m < r.options.methods.size(); ++m) {
      for (int p = 0; p < (ev ? 2 : 1); ++p) {
        for (auto cv : {CrossValidation::kLeaveOneOut, CrossValidation::kLeaveGroupOut}) {
          const LocalizationEvaluation& e = evaluation(obj, m, cv, p == 1);
          CalibrationLine line{obj.object, loc::method_name(r.options.methods[m]), cross_validation_name(cv),
                               p == 0 ? "thesis" : "evidence", e.calibration, e.calibration_raw};
          if (k == all.size()) {
            all.push_back(line);
            all.back().object = "all";
          } else {
            all[k].calibrated = pooled(all[k].calibrated, line.calibrated);
            all[k].raw = pooled(all[k].raw, line.raw);
          }
          ++k;
          out.push_back(std::move(line));
        }
      }
    }
  }
  if (r.objects.size() > 1) out.insert(out.end(), all.begin(), all.end());
  return out;
}

double fraction(int k, int n) { return n > 0 ? static_cast<double>(k) / n : 0.0; }

}  // namespace

std::string uncertainty_calibration_markdown(const LocalizationReproduction& r) {
  std::ostringstream s;
  const auto& g1 = kGaussianCoverage1d;
  const auto& g2 = kGaussianCoverage2d;
  s << "Calibration of the reported uncertainty: the fraction of held-out trials whose error (best mode - truth) lies "
       "within 1, 2 and 3 standard deviations of the best mode's covariance, per axis and as a 2-D position "
       "Mahalanobis distance, beside a Gaussian's (first row). `raw`: the method's own spread; `calibrated`: scaled "
       "by the position and angle factors fitted on each fold's training grasps only (inner cross-validation, "
       "LocalizationSetup::calibration_folds; the scale column is their mean). sd: the mean reported standard "
       "deviations; weight: the mean evidence share of the best mode. `all`: every object pooled.\n\n";
  s << "| object | method | cv | protocol | spread | trials | x 1 / 2 / 3 sd | y 1 / 2 / 3 sd | angle 1 / 2 / 3 sd | "
       "position 2-D 1 / 2 / 3 sd | sd x / y cm | sd angle deg | scale position / angle | weight |\n";
  s << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  const auto pct = [](double f) { return fixed(100.0 * f, 0) + " %"; };
  const auto three = [&](int a, int b, int c, int n) {
    return pct(fraction(a, n)) + " / " + pct(fraction(b, n)) + " / " + pct(fraction(c, n));
  };
  const std::string g1s = pct(g1[0]) + " / " + pct(g1[1]) + " / " + pct(g1[2]);
  s << "| Gaussian | | | | expected | | " << g1s << " | " << g1s << " | " << g1s << " | " << pct(g2[0]) << " / "
    << pct(g2[1]) << " / " << pct(g2[2]) << " | | | | |\n";
  for (const auto& l : calibration_lines(r)) {
    for (int raw = 1; raw >= 0; --raw) {
      const auto& c = raw ? l.raw : l.calibrated;
      const int n = c.trials;
      s << "| " << (l.object == "all" ? std::string("**all**") : display_name(l.object)) << " | " << l.method << " | "
        << l.cv << " | " << l.protocol << " | " << (raw ? "raw" : "calibrated") << " | " << n << " | "
        << three(c.x_1sd, c.x_2sd, c.x_3sd, n) << " | " << three(c.y_1sd, c.y_2sd, c.y_3sd, n) << " | "
        << three(c.angle_1sd, c.angle_2sd, c.angle_3sd, n) << " | "
        << three(c.position_1sd, c.position_2sd, c.position_3sd, n) << " | " << fixed(c.mean_sd_x_cm) << " / "
        << fixed(c.mean_sd_y_cm) << " | " << fixed(c.mean_sd_angle_deg) << " | " << fixed(c.mean_position_scale) << " / "
        << fixed(c.mean_angle_scale) << " | " << fixed(c.mean_weight) << " |\n";
    }
  }
  return s.str();
}

std::string uncertainty_calibration_csv(const LocalizationReproduction& r) {
  std::ostringstream s;
  const auto num = [](double v) { return fixed(v, 4); };
  s << "object,method,cv,protocol,spread,trials,x_1sd,x_2sd,x_3sd,y_1sd,y_2sd,y_3sd,angle_1sd,angle_2sd,angle_3sd,"
       "position_1sd,position_2sd,position_3sd,mean_sd_x_cm,mean_sd_y_cm,mean_sd_angle_deg,mean_weight,"
       "mean_position_scale,mean_angle_scale\n";
  for (const auto& l : calibration_lines(r)) {
    for (int raw = 1; raw >= 0; --raw) {
      const auto& c = raw ? l.raw : l.calibrated;
      const int n = c.trials;
      s << l.object << "," << l.method << "," << l.cv << "," << l.protocol << "," << (raw ? "raw" : "calibrated") << ","
        << n;
      for (int k : {c.x_1sd, c.x_2sd, c.x_3sd, c.y_1sd, c.y_2sd, c.y_3sd, c.angle_1sd, c.angle_2sd, c.angle_3sd,
                    c.position_1sd, c.position_2sd, c.position_3sd}) {
        s << "," << num(fraction(k, n));
      }
      s << "," << num(c.mean_sd_x_cm) << "," << num(c.mean_sd_y_cm) << "," << num(c.mean_sd_angle_deg) << ","
        << num(c.mean_weight) << "," << num(c.mean_position_scale) << "," << num(c.mean_angle_scale) << "\n";
    }
  }
  return s.str();
}

void write_aligned_cloud_figure(const LocalizationReproduction& r, const std::filesystem::path& path) {
  std::vector<const LocalizationReproductionObject*> shown;
  if (!r.objects.empty()) shown.push_back(&r.objects.front());
  for (const auto& o : r.objects) {
    if (o.object == "saw" && &o != shown.front()) shown.push_back(&o);
  }
  if (shown.size() < 2 && r.objects.size() > 1) shown.push_back(&r.objects[1]);
  io::Figure fig(560 * static_cast<int>(std::max<std::size_t>(1, shown.size())), 520, 1,
                 static_cast<int>(std::max<std::size_t>(1, shown.size())));
  for (std::size_t k = 0; k < shown.size(); ++k) {
    const CloudPanel p = aligned_clouds(*shown[k], r.options.setup);
    io::Axes axes;
    axes.title = display_name(p.object) + ": grasp " + std::to_string(p.held_out) + " aligned by ICP (error " +
                 fixed(p.position_error_cm, 1) + " cm, " + fixed(p.angle_error_deg, 1) + " deg)";
    axes.x_label = "object x [cm]";
    axes.y_label = "object y [cm]";
    std::vector<io::Series> series;
    io::Series model{.x = p.model_x, .y = p.model_y, .label = "model cloud (other grasps)", .colour = 0,
                     .markers = true, .line = false, .thickness = 1};
    io::Series truth{.x = p.true_x, .y = p.true_y, .label = "new grasp at its true pose", .colour = 2,
                     .markers = true, .line = false, .thickness = 3};
    io::Series icp{.x = p.icp_x, .y = p.icp_y, .label = "new grasp aligned by ICP", .colour = 1, .markers = true,
                   .line = false, .thickness = 2};
    series.push_back(std::move(model));
    series.push_back(std::move(truth));
    series.push_back(std::move(icp));
    fig.line_plot(static_cast<int>(k), axes, series);
  }
  fig.save(path);
}

std::string localization_reproduction_command(const LocalizationReproductionOptions& o) {
  const LocalizationReproductionOptions d;
  std::string c = "tactus-headless reproduce localization --seed " + std::to_string(o.seed);
  const auto join = [](const auto& items, const auto& name) {
    std::string s;
    for (const auto& i : items) s += (s.empty() ? "" : ",") + name(i);
    return s;
  };
  if (o.objects != d.objects) c += " --objects " + join(o.objects, [](const std::string& n) { return n; });
  if (o.methods != d.methods) c += " --methods " + join(o.methods, [](loc::Method m) { return loc::method_name(m); });
  if (o.grasps_per_object != d.grasps_per_object) c += " --grasps " + std::to_string(o.grasps_per_object);
  if (o.group_size != d.group_size) c += " --group-size " + std::to_string(o.group_size);
  if (o.grip_force_n != d.grip_force_n) c += " --force " + fixed(o.grip_force_n, 1);
  if (!o.setup.params.voting.prior.from_training) c += " --angle-prior any";
  if (o.frames_per_grasp != d.frames_per_grasp) c += " --frames " + std::to_string(o.frames_per_grasp);
  if (o.phases) c += " --phases";
  if (o.setup.calibration_folds != d.setup.calibration_folds) c += " --calibration-folds " + std::to_string(o.setup.calibration_folds);
  if (o.regrasp_cm) {
    c += " --regrasp-cm " + fixed(*o.regrasp_cm, 1);
    if (o.regrasp_objects != d.regrasp_objects) c += " --regrasp-objects " + join(o.regrasp_objects, [](const std::string& n) { return n; });
  }
  return c;
}

std::vector<std::filesystem::path> write_localization_reproduction(const LocalizationReproduction& r,
                                                                   const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError(dir.string() + ": cannot create the output directory (" + ec.message() + ")");
  std::vector<std::filesystem::path> written;
  const auto put = [&](const std::filesystem::path& p, const std::string& text) {
    io::write_file_atomic(p, text);
    written.push_back(p);
  };
  put(dir / "table_4_1.md", localization_table_markdown(r, CrossValidation::kLeaveOneOut));
  put(dir / "table_4_1.csv", localization_table_csv(r, CrossValidation::kLeaveOneOut));
  put(dir / "table_4_2.md", localization_table_markdown(r, CrossValidation::kLeaveGroupOut));
  put(dir / "table_4_2.csv", localization_table_csv(r, CrossValidation::kLeaveGroupOut));
  if (has_new_evidence(r.options)) {
    put(dir / "table_4_1_evidence.md", localization_table_markdown(r, CrossValidation::kLeaveOneOut, true));
    put(dir / "table_4_1_evidence.csv", localization_table_csv(r, CrossValidation::kLeaveOneOut, true));
    put(dir / "table_4_2_evidence.md", localization_table_markdown(r, CrossValidation::kLeaveGroupOut, true));
    put(dir / "table_4_2_evidence.csv", localization_table_csv(r, CrossValidation::kLeaveGroupOut, true));
  }
  put(dir / "uncertainty_calibration.md", uncertainty_calibration_markdown(r));
  put(dir / "uncertainty_calibration.csv", uncertainty_calibration_csv(r));
  const auto fig = dir / "fig_2_3_aligned_clouds.png";
  write_aligned_cloud_figure(r, fig);
  written.push_back(fig);
  for (const auto& o : r.objects) {
    const auto p = dir / ("grasps_" + o.object + ".jsonl");
    io::write_grasp_dataset(p, o.data);
    written.push_back(p);
  }
  return written;
}

}  // namespace tactus::tasks
