#include "engine/tasks/timeseries_experiment.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <thread>

#include "algorithms/common/angles.hpp"
#include "algorithms/common/error.hpp"
#include "algorithms/common/rng.hpp"
#include "algorithms/localization/pose_error.hpp"
#include "algorithms/tactile/alignment.hpp"
#include "algorithms/tactile/dtw.hpp"
#include "algorithms/tactile/evaluation.hpp"
#include "algorithms/tactile/normalization.hpp"
#include "engine/io/atomic_file.hpp"
#include "engine/io/csv.hpp"
#include "engine/io/plot_png.hpp"

namespace tactus::tasks {

namespace loc = localization;

std::string series_localization_name(SeriesLocalization s) {
  return s == SeriesLocalization::kVoting ? "voting" : "true-pose";
}

SeriesLocalization series_localization_from_name(const std::string& name) {
  if (name == "voting") return SeriesLocalization::kVoting;
  if (name == "true-pose") return SeriesLocalization::kTruePose;
  throw InputError("unknown series localization '" + name + "'; choose voting or true-pose");
}

Eigen::MatrixXd recording_frames(const io::Recording& recording) {
  if (recording.frames.empty()) throw InputError("recording has no frames");
  const auto cells = recording.frames.front().sensors.pressure.pressure_kpa.size();
  Eigen::MatrixXd m(cells, static_cast<Eigen::Index>(recording.frames.size()));
  for (std::size_t k = 0; k < recording.frames.size(); ++k) {
    const auto& p = recording.frames[k].sensors.pressure.pressure_kpa;
    if (p.size() != cells) throw InputError("recording frame " + std::to_string(k) + " has a different cell count");
    m.col(static_cast<Eigen::Index>(k)) = p;
  }
  return m;
}

Eigen::MatrixXd prepare_series(const Eigen::MatrixXd& frames, const SensorLayout& layout, const Se2& estimated,
                               const Se2& reference) {
  const ImageWarper warper(std::make_shared<SensorLayout>(layout));
  Eigen::MatrixXd out = warper.warp_frames(frames, alignment_motion(estimated, reference));
  subtract_first_frame(out);
  standardize_cells(out);
  return out;
}

void within_between(const Eigen::MatrixXd& s, const std::vector<int>& classes, double& within, double& between,
                    std::vector<double>& class_within) {
  const auto n = static_cast<Eigen::Index>(classes.size());
  const int k = classes.empty() ? 0 : *std::max_element(classes.begin(), classes.end()) + 1;
  std::vector<double> cw_sum(static_cast<std::size_t>(k), 0.0);
  std::vector<long long> cw_n(static_cast<std::size_t>(k), 0);
  double w = 0, b = 0;
  long long nw = 0, nb = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < n; ++j) {
      if (i == j) continue;
      const int ci = classes[static_cast<std::size_t>(i)], cj = classes[static_cast<std::size_t>(j)];
      if (ci == cj) {
        w += s(i, j);
        ++nw;
        cw_sum[static_cast<std::size_t>(ci)] += s(i, j);
        ++cw_n[static_cast<std::size_t>(ci)];
      } else {
        b += s(i, j);
        ++nb;
      }
    }
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  within = nw > 0 ? w / static_cast<double>(nw) : nan;
  between = nb > 0 ? b / static_cast<double>(nb) : nan;
  class_within.assign(static_cast<std::size_t>(k), nan);
  for (int c = 0; c < k; ++c) {
    if (cw_n[static_cast<std::size_t>(c)] > 0) {
      class_within[static_cast<std::size_t>(c)] = cw_sum[static_cast<std::size_t>(c)] / static_cast<double>(cw_n[static_cast<std::size_t>(c)]);
    }
  }
}

Eigen::MatrixXd dtw_matrix(const KernelSimilarity& kernel, const std::vector<Eigen::MatrixXd>& series,
                           int window_frames, int threads) {
  const int n = static_cast<int>(series.size());
  std::vector<std::pair<int, int>> pairs;
  for (int a = 0; a < n; ++a) {
    for (int b = a; b < n; ++b) pairs.emplace_back(a, b);
  }
  Eigen::MatrixXd out(n, n);
  std::atomic<std::size_t> next{0};
  auto worker = [&]() {
    for (std::size_t p = next++; p < pairs.size(); p = next++) {
      const auto [a, b] = pairs[p];
      const double v = dtw_similarity(kernel, series[static_cast<std::size_t>(a)], series[static_cast<std::size_t>(b)],
                                      window_frames);
      out(a, b) = v;
      out(b, a) = v;
    }
  };
  const int t = std::max(1, std::min<int>(threads, static_cast<int>(pairs.size())));
  std::vector<std::thread> pool;
  for (int k = 1; k < t; ++k) pool.emplace_back(worker);
  worker();
  for (auto& th : pool) th.join();
  return out;
}

namespace {

// The best mode of an estimate within +-90 degrees of `angle` (the estimate's best if none is).
Se2 mode_near_angle(const loc::PoseEstimate& e, double angle) {
  for (const auto& m : e.modes) {
    if (std::abs(angle_diff(m.pose.theta, angle)) <= 0.5 * kPi) return m.pose;
  }
  return e.pose;
}

}  // namespace

TimeseriesResult run_timeseries_experiment(const std::vector<io::Recording>& recordings,
                                           const std::vector<std::string>& names, const scene::ObjectModel& object,
                                           const loc::LocalizationModel* model, const TimeseriesOptions& o) {
  if (recordings.size() < 2) throw InputError("time-series experiment: needs at least 2 recordings, got " + std::to_string(recordings.size()));
  if (names.size() != recordings.size()) throw InputError("time-series experiment: one name per recording is needed");
  if (o.localization == SeriesLocalization::kVoting && model == nullptr) {
    throw InputError("time-series experiment: voting localization needs a model (or choose true-pose)");
  }
  const auto layout = recordings.front().header.layout;
  if (!layout) throw InputError(names.front() + ": recording has no sensor layout");
  const Se2 reference = o.reference_pose.value_or(Se2{-object.grasp.grip_point_m.x(), -object.grasp.grip_point_m.y(), 0.0});
  const double symmetry = deg_to_rad(object.symmetry_deg);

  TimeseriesResult r;
  r.localization = series_localization_name(o.localization);
  std::vector<Eigen::MatrixXd> prepared;
  std::vector<int> classes;
  double sum_pos = 0, sum_ang = 0;
  int with_truth = 0;
  for (std::size_t i = 0; i < recordings.size(); ++i) {
    const io::Recording& rec = recordings[i];
    if (!rec.header.layout || rec.header.layout->total_cells() != layout->total_cells()) {
      throw InputError(names[i] + ": sensor layout differs from " + names.front() + "'s");
    }
    if (rec.frames.empty()) throw InputError(names[i] + ": recording has no frames");
    SeriesInfo s;
    s.name = names[i];
    s.task = rec.header.task;
    auto it = std::find(r.classes.begin(), r.classes.end(), s.task);
    if (it == r.classes.end()) {
      r.classes.push_back(s.task);
      it = r.classes.end() - 1;
    }
    s.class_index = static_cast<int>(it - r.classes.begin());
    const Eigen::MatrixXd frames = recording_frames(rec);
    s.frames = static_cast<int>(frames.cols());
    s.duration_s = rec.frames.back().sensors.t - rec.frames.front().sensors.t;
    if (rec.frames.front().object_in_hand) {
      s.true_first_pose = pose_from_in_hand(*rec.frames.front().object_in_hand);
      s.has_true_pose = true;
    }
    if (o.localization == SeriesLocalization::kTruePose) {
      if (!s.has_true_pose) throw InputError(names[i] + ": no object_in_hand in the first frame; true-pose alignment needs it");
      s.estimated_pose = s.true_first_pose;
    } else {
      const TactileImage first(layout, frames.col(0));
      const loc::ObservedGrasp observed{loc::extract_observations(first, o.setup.features), Se2::identity()};
      const loc::PoseEstimate e = loc::infer_pose(*model, {observed}, Rng(o.setup.seed).split(i).next_u64());
      if (e.valid) {
        s.estimated_pose = o.angle_prior ? mode_near_angle(e, reference.theta) : e.pose;
      } else {
        s.localized = false;
        s.estimated_pose = reference;
        ++r.failed_localizations;
      }
    }
    if (s.has_true_pose) {
      const loc::PoseError err = loc::pose_error(s.estimated_pose, s.true_first_pose, symmetry);
      s.position_error_cm = 100.0 * err.position_m;
      s.angle_error_deg = rad_to_deg(err.angle_rad);
      sum_pos += s.position_error_cm;
      sum_ang += s.angle_error_deg;
      ++with_truth;
    }
    prepared.push_back(prepare_series(frames, *layout, s.estimated_pose, reference));
    classes.push_back(s.class_index);
    r.series.push_back(std::move(s));
  }
  if (with_truth > 0) {
    r.mean_position_error_cm = sum_pos / with_truth;
    r.mean_angle_error_deg = sum_ang / with_truth;
  }
  const KernelSimilarity kernel(*layout, o.kernel);
  r.dtw = dtw_matrix(kernel, prepared, o.window_frames, o.threads);
  r.similarity = cosine_normalized(r.dtw);
  r.loo_1nn_accuracy = leave_one_out_1nn_accuracy(r.similarity, classes);
  r.loo_1nn_accuracy_raw = leave_one_out_1nn_accuracy(r.dtw, classes);
  within_between(r.similarity, classes, r.within_mean, r.between_mean, r.class_within_mean);
  return r;
}

std::vector<std::filesystem::path> write_timeseries_files(const std::filesystem::path& dir, const TimeseriesResult& r) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (!std::filesystem::is_directory(dir)) throw InputError("cannot create directory '" + dir.string() + "'");
  const auto n = static_cast<Eigen::Index>(r.series.size());
  std::vector<std::string> header;
  for (const auto& s : r.series) header.push_back(std::filesystem::path(s.name).stem().string());
  std::vector<std::filesystem::path> written;
  io::write_csv_atomic(dir / "similarity.csv", header, r.similarity);
  written.push_back(dir / "similarity.csv");
  io::write_csv_atomic(dir / "dtw_raw.csv", header, r.dtw);
  written.push_back(dir / "dtw_raw.csv");

  // One row per series; the name and task are text, so this table is written by hand.
  std::string csv = "series,task,class,frames,duration_s,localized,true_x_cm,true_y_cm,true_angle_deg,"
                    "estimated_x_cm,estimated_y_cm,estimated_angle_deg,position_error_cm,angle_error_deg,"
                    "nearest_neighbour,nearest_task,mean_similarity_same_task,mean_similarity_other_task\n";
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto& s = r.series[static_cast<std::size_t>(i)];
    Eigen::Index best = -1;
    double same = 0, other = 0;
    int ns = 0, no = 0;
    for (Eigen::Index j = 0; j < n; ++j) {
      if (j == i) continue;
      if (best < 0 || r.similarity(i, j) > r.similarity(i, best)) best = j;
      if (r.series[static_cast<std::size_t>(j)].class_index == s.class_index) {
        same += r.similarity(i, j);
        ++ns;
      } else {
        other += r.similarity(i, j);
        ++no;
      }
    }
    const auto num = [](double v) { return io::format_number(v); };
    const auto& nb = r.series[static_cast<std::size_t>(best)];
    csv += header[static_cast<std::size_t>(i)] + "," + s.task + "," + std::to_string(s.class_index) + "," +
           std::to_string(s.frames) + "," + num(s.duration_s) + "," + (s.localized ? "1" : "0") + "," +
           num(100 * s.true_first_pose.x) + "," + num(100 * s.true_first_pose.y) + "," +
           num(rad_to_deg(s.true_first_pose.theta)) + "," + num(100 * s.estimated_pose.x) + "," +
           num(100 * s.estimated_pose.y) + "," + num(rad_to_deg(s.estimated_pose.theta)) + "," +
           num(s.position_error_cm) + "," + num(s.angle_error_deg) + "," + header[static_cast<std::size_t>(best)] + "," +
           nb.task + "," + (ns ? num(same / ns) : "nan") + "," + (no ? num(other / no) : "nan") + "\n";
  }
  io::write_file_atomic(dir / "series.csv", csv);
  written.push_back(dir / "series.csv");

  io::Figure fig(760, 900, std::vector<double>{5, 1});
  io::Axes h;
  h.title = "DTW similarity of tactile series (cosine-normalized)";
  h.x_label = "series";
  h.y_label = "series";
  fig.heat_map(0, h, r.similarity, std::nullopt, "similarity");
  std::vector<double> t;
  std::vector<int> labels;
  for (Eigen::Index i = 0; i < n; ++i) {
    t.push_back(static_cast<double>(i));
    labels.push_back(r.series[static_cast<std::size_t>(i)].class_index);
  }
  io::Axes s;
  s.title = "action of each series";
  s.x_label = "series";
  fig.label_strip(1, s, t, labels, r.classes);
  fig.save(dir / "fig4_3.png");
  written.push_back(dir / "fig4_3.png");
  return written;
}

GraspCollectionOptions default_grasp_options() {
  GraspCollectionOptions g;
  g.count = 40;
  g.offset_cm = 4.0;
  g.angle_min_deg = -45.0;
  g.angle_max_deg = 45.0;
  return g;
}

TimeseriesReproduction reproduce_timeseries(const TimeseriesReproductionOptions& o, std::uint64_t seed,
                                            const std::filesystem::path& dir, const StepProgress& progress) {
  using clock = std::chrono::steady_clock;
  const auto seconds_since = [](clock::time_point t0) { return std::chrono::duration<double>(clock::now() - t0).count(); };
  const auto say = [&](const std::string& s) {
    if (progress) progress(s);
  };
  // Every input is checked before anything is computed or written.
  const scene::SceneSpec base = scene::load_scene(o.scene);
  const scene::ObjectModel object = scene::load_object(o.object);
  std::vector<std::filesystem::path> files;
  if (o.existing_actions) files = io::recording_files(*o.existing_actions);
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (!std::filesystem::is_directory(dir)) throw InputError("cannot create directory '" + dir.string() + "'");
  const Rng master(seed);
  TimeseriesReproduction out;

  std::optional<loc::LocalizationModel> model;
  if (o.analysis.localization == SeriesLocalization::kVoting) {
    const auto t0 = clock::now();
    const io::GraspDataset data = collect_grasps(base, object, o.grasps, master.split(1).next_u64() >> 1,
                                                 [&](int done, int total) {
                                                   if (done % 10 == 0 || done == total) {
                                                     say("grasps: " + std::to_string(done) + "/" + std::to_string(total));
                                                   }
                                                 });
    out.dataset_file = dir / ("grasps_" + object.name + ".jsonl");
    io::write_grasp_dataset(out.dataset_file, data);
    std::vector<int> all(data.grasps.size());
    for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
    model = loc::fit_model(o.analysis.setup.method, training_grasps(data, all, o.analysis.setup), o.analysis.setup.params,
                           o.analysis.setup.seed);
    out.grasps_s = seconds_since(t0);
  }

  if (!o.existing_actions) {
    const auto t0 = clock::now();
    ActionSetOptions a = o.actions;
    a.threads = o.threads;
    out.actions = record_inhand_actions(base, object, a, master.split(2).next_u64() >> 1, dir / "actions",
                                        [&](int done, int total) {
                                          if (done % 10 == 0 || done == total) {
                                            say("actions: " + std::to_string(done) + "/" + std::to_string(total));
                                          }
                                        });
    for (const auto& s : out.actions) files.push_back(s.file);
    out.actions_s = seconds_since(t0);
  }

  const auto t0 = clock::now();
  std::vector<io::Recording> recordings;
  std::vector<std::string> names;
  for (const auto& f : files) {
    recordings.push_back(io::read_recording(f));
    names.push_back(f.filename().string());
  }
  if (o.existing_actions) {
    // Pushes first, then pulls, then any other task (file order within each), as in Fig. 4.3.
    const auto rank = [&](std::size_t i) {
      const std::string& t = recordings[i].header.task;
      return t == "push" ? 0 : t == "pull" ? 1 : 2;
    };
    std::vector<std::size_t> order(recordings.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return rank(a) < rank(b); });
    std::vector<io::Recording> r2;
    std::vector<std::string> n2;
    for (std::size_t i : order) {
      r2.push_back(std::move(recordings[i]));
      n2.push_back(names[i]);
    }
    recordings = std::move(r2);
    names = std::move(n2);
  }
  TimeseriesOptions analysis = o.analysis;
  analysis.threads = o.threads;
  say("time series: DTW of " + std::to_string(files.size()) + " series");
  out.result = run_timeseries_experiment(recordings, names, object, model ? &*model : nullptr, analysis);
  out.files = write_timeseries_files(dir, out.result);
  out.analysis_s = seconds_since(t0);
  return out;
}

}  // namespace tactus::tasks
