#include "engine/tasks/localization_eval.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <utility>

#include "algorithms/common/angles.hpp"
#include "algorithms/common/error.hpp"
#include "algorithms/common/rng.hpp"
#include "algorithms/localization/mode_uncertainty.hpp"
#include "algorithms/localization/pose_error.hpp"

namespace tactus::tasks {

namespace loc = localization;

namespace {

constexpr double kCmPerM = 100.0;

// Independent seeds for the fit and the inference of trial t, whatever the order trials run in.
std::uint64_t trial_seed(std::uint64_t seed, int trial, int purpose) {
  return Rng(seed).split(static_cast<std::uint64_t>(trial) * 2 + static_cast<std::uint64_t>(purpose) + 1).next_u64();
}

// The seed of trial t's inner calibration: a stream of its own (the fit and inference seeds above
// keep the values they always had).
std::uint64_t calibration_seed(std::uint64_t seed, int trial) {
  return Rng(seed).split(0x63616c6962ULL).split(static_cast<std::uint64_t>(trial)).next_u64();
}

const scene::InHandPose& true_pose_of(const io::GraspRecord& g) {
  if (!g.true_pose) {
    throw InputError("grasp " + std::to_string(g.index) +
                     " has no true_pose; cross-validation needs the true pose of every grasp");
  }
  return *g.true_pose;
}

}  // namespace

std::string cross_validation_name(CrossValidation cv) {
  return cv == CrossValidation::kLeaveOneOut ? "loo" : "l10o";
}

Se2 pose_from_in_hand(const scene::InHandPose& p) {
  return {p.x_cm / kCmPerM, p.y_cm / kCmPerM, wrap_angle(deg_to_rad(p.angle_deg))};
}

scene::InHandPose in_hand_from_pose(const Se2& p) {
  scene::InHandPose out;
  out.x_cm = p.x * kCmPerM;
  out.y_cm = p.y * kCmPerM;
  out.angle_deg = rad_to_deg(wrap_angle(p.theta));
  return out;
}

std::vector<loc::Observation> grasp_observations(const io::GraspRecord& grasp, const LocalizationSetup& setup) {
  return loc::extract_observations(io::grasp_image(grasp, setup.frames), setup.features);
}

std::vector<loc::TrainingGrasp> grasp_training_parts(const io::GraspRecord& grasp, const LocalizationSetup& setup) {
  std::vector<loc::TrainingGrasp> out;
  out.push_back({grasp_observations(grasp, setup), pose_from_in_hand(true_pose_of(grasp))});
  if (!setup.explore) return out;
  const auto stages = io::grasp_stages(grasp);
  for (std::size_t s = 1; s < stages.size(); ++s) {
    if (!stages[s].true_pose) continue;
    out.push_back({loc::extract_observations(io::stage_image(grasp, stages[s]), setup.features),
                   pose_from_in_hand(*stages[s].true_pose)});
  }
  return out;
}

std::vector<loc::ObservedGrasp> grasp_observed_parts(const io::GraspRecord& grasp, const LocalizationSetup& setup) {
  const auto stages = io::grasp_stages(grasp);
  std::vector<loc::ObservedGrasp> out;
  const std::size_t used = setup.explore ? stages.size() : 1;
  for (std::size_t s = 0; s < used; ++s) {
    const Se2 to_first = s == 0 ? Se2::identity() : pose_from_in_hand(stages[s].hand_pose);
    if (setup.frames == io::FrameChoice::kFuse) {
      double rest_total = 0.0;
      int rest_count = 0;
      for (int f : stages[s].frames) {
        const auto& fr = grasp.frames[static_cast<std::size_t>(f)];
        if (fr.phase != io::FramePhase::kRest) continue;
        rest_total += fr.pressure.pressure_kpa.sum();
        ++rest_count;
      }
      const double rest_mean = rest_count > 0 ? rest_total / rest_count : 0.0;
      for (int f : stages[s].frames) {
        const auto& fr = grasp.frames[static_cast<std::size_t>(f)];
        const auto& use = setup.fuse_phases;
        if (std::find(use.begin(), use.end(), fr.phase) == use.end()) continue;
        double weight = 1.0;
        if (fr.phase != io::FramePhase::kRest && rest_mean > 0.0) {
          weight = std::clamp(fr.pressure.pressure_kpa.sum() / rest_mean, 0.0, 1.0);
        }
        if (!(weight > 0.0)) continue;
        out.push_back({loc::extract_observations(fr.pressure, setup.features), to_first, weight});
      }
    } else if (setup.frames == io::FrameChoice::kLast) {
      const int last = io::stage_rest_frames(grasp, stages[s]).back();
      out.push_back({loc::extract_observations(grasp.frames[static_cast<std::size_t>(last)].pressure, setup.features),
                     to_first});
    } else {
      out.push_back({loc::extract_observations(io::stage_image(grasp, stages[s]), setup.features), to_first});
    }
  }
  return out;
}

namespace {

// estimate - truth, the angle as the signed difference to the nearest symmetric copy of the truth.
Eigen::Vector3d signed_error(const loc::PoseMode& best, const Se2& truth, double symmetry_rad) {
  double da = angle_diff(best.pose.theta, truth.theta);
  if (symmetry_rad > 0.0) da = da - symmetry_rad * std::round(da / symmetry_rad);
  return {best.pose.x - truth.x, best.pose.y - truth.y, da};
}

double coverage_mismatch(const std::vector<double>& v, double s, const double* expected) {
  double sum = 0.0;
  for (int k = 1; k <= 3; ++k) {
    int in = 0;
    for (double x : v) in += x <= k * s ? 1 : 0;
    const double d = static_cast<double>(in) / static_cast<double>(v.size()) - expected[k - 1];
    sum += d * d;
  }
  return sum;
}

}  // namespace

double fit_spread_scale(const std::vector<double>& normalized, int dimension) {
  const double* expected = dimension == 2 ? kGaussianCoverage2d : kGaussianCoverage1d;
  // The mismatch only changes where some value crosses a level (s = x / k), so it is constant
  // between two neighbouring crossings. Each interval's mismatch is evaluated inside it (at its
  // midpoint; the open ends at half the smallest and 1.5 times the largest crossing), not on a
  // crossing: there x <= k * (x / k) holds or not by the last bit, which moved fitted factors by
  // several percent when an estimate changed in its last bit. The factor returned is the best
  // interval's lower end, the smallest scale with that coverage (the first interval's midpoint).
  std::vector<double> crossings;
  for (double x : normalized) {
    if (!std::isfinite(x) || !(x > 0.0)) continue;
    for (int k = 1; k <= 3; ++k) crossings.push_back(x / k);
  }
  if (crossings.empty()) return 1.0;
  std::sort(crossings.begin(), crossings.end());
  crossings.erase(std::unique(crossings.begin(), crossings.end()), crossings.end());
  // (inside the interval, the factor returned for it)
  std::vector<std::pair<double, double>> intervals{{0.5 * crossings.front(), 0.5 * crossings.front()}};
  for (std::size_t i = 0; i + 1 < crossings.size(); ++i) {
    intervals.emplace_back(0.5 * (crossings[i] + crossings[i + 1]), crossings[i]);
  }
  intervals.emplace_back(1.5 * crossings.back(), crossings.back());
  double best = std::numeric_limits<double>::infinity();
  std::vector<double> tied;
  for (const auto& [inside, factor] : intervals) {
    const double m = coverage_mismatch(normalized, inside, expected);
    if (m < best - 1e-12) {
      best = m;
      tied.assign(1, factor);
    } else if (m <= best + 1e-12) {
      tied.push_back(factor);
    }
  }
  return tied[tied.size() / 2];
}

SpreadScale fit_spread_scales(const std::vector<loc::PoseMode>& best, const std::vector<Se2>& truth,
                              double symmetry_rad) {
  std::vector<double> position, angle;
  for (std::size_t i = 0; i < best.size(); ++i) {
    const Eigen::Vector3d e = signed_error(best[i], truth[i], symmetry_rad);
    position.push_back(std::sqrt(loc::position_mahalanobis2(best[i], e.head<2>())));
    const double sd = std::sqrt(std::max(0.0, best[i].covariance(2, 2)));
    angle.push_back(sd > 0.0 ? std::abs(e(2)) / sd
                             : (e(2) == 0.0 ? 0.0 : std::numeric_limits<double>::infinity()));
  }
  SpreadScale s;
  s.trials = static_cast<int>(best.size());
  s.position = fit_spread_scale(position, 2);
  s.angle = fit_spread_scale(angle, 1);
  return s;
}

void apply_spread_scale(loc::PoseEstimate& estimate, const SpreadScale& scale) {
  const Eigen::Vector3d d(scale.position, scale.position, scale.angle);
  for (auto& m : estimate.modes) m.covariance = d.asDiagonal() * m.covariance * d.asDiagonal();
}

void add_to_calibration(UncertaintyCalibration& c, const loc::PoseMode& best, const Se2& truth, double symmetry_rad) {
  const Eigen::Vector3d e = signed_error(best, truth, symmetry_rad);
  const Eigen::Vector3d sd = best.covariance.diagonal().cwiseMax(0.0).cwiseSqrt();
  auto within = [&](int axis, double k) { return std::abs(e(axis)) <= k * sd(axis) ? 1 : 0; };
  ++c.trials;
  c.x_1sd += within(0, 1.0);
  c.x_2sd += within(0, 2.0);
  c.x_3sd += within(0, 3.0);
  c.y_1sd += within(1, 1.0);
  c.y_2sd += within(1, 2.0);
  c.y_3sd += within(1, 3.0);
  c.angle_1sd += within(2, 1.0);
  c.angle_2sd += within(2, 2.0);
  c.angle_3sd += within(2, 3.0);
  const double m2 = loc::position_mahalanobis2(best, e.head<2>());
  c.position_1sd += m2 <= 1.0 ? 1 : 0;
  c.position_2sd += m2 <= 4.0 ? 1 : 0;
  c.position_3sd += m2 <= 9.0 ? 1 : 0;
  c.mean_sd_x_cm += sd(0) * kCmPerM;
  c.mean_sd_y_cm += sd(1) * kCmPerM;
  c.mean_sd_angle_deg += rad_to_deg(sd(2));
  c.mean_weight += best.weight;
}

void finish_calibration(UncertaintyCalibration& c) {
  if (c.trials == 0) return;
  const double n = static_cast<double>(c.trials);
  c.mean_sd_x_cm /= n;
  c.mean_sd_y_cm /= n;
  c.mean_sd_angle_deg /= n;
  c.mean_weight /= n;
}

std::vector<loc::TrainingGrasp> training_grasps(const io::GraspDataset& data, const std::vector<int>& positions,
                                                const LocalizationSetup& setup) {
  std::vector<loc::TrainingGrasp> out;
  out.reserve(positions.size());
  for (int i : positions) {
    for (auto& part : grasp_training_parts(data.grasps[static_cast<std::size_t>(i)], setup)) out.push_back(std::move(part));
  }
  return out;
}

std::vector<std::vector<int>> leave_group_out_groups(int grasp_count, int group_size, std::uint64_t seed) {
  std::vector<int> order(static_cast<std::size_t>(std::max(0, grasp_count)));
  std::iota(order.begin(), order.end(), 0);
  Rng rng(seed);
  for (std::size_t i = order.size(); i > 1; --i) std::swap(order[i - 1], order[rng.below(i)]);
  std::vector<std::vector<int>> groups;
  for (std::size_t start = 0; start < order.size(); start += static_cast<std::size_t>(group_size)) {
    const std::size_t end = std::min(order.size(), start + static_cast<std::size_t>(group_size));
    std::vector<int> g(order.begin() + static_cast<std::ptrdiff_t>(start), order.begin() + static_cast<std::ptrdiff_t>(end));
    std::sort(g.begin(), g.end());
    groups.push_back(std::move(g));
  }
  return groups;
}

namespace {

// The spread scales for a model of the grasps at `train` (positions into all / seen), from an
// inner cross-validation on those grasps only (LocalizationSetup::calibration_folds): each inner
// held-out grasp is localized alone, as in leave-one-out.
SpreadScale inner_spread_scale(const std::vector<std::vector<loc::TrainingGrasp>>& all,
                               const std::vector<std::vector<loc::ObservedGrasp>>& seen, std::vector<int> train,
                               const LocalizationSetup& setup, double symmetry, std::uint64_t seed) {
  Rng rng(seed);
  for (std::size_t i = train.size(); i > 1; --i) std::swap(train[i - 1], train[rng.below(i)]);
  const std::size_t used = std::min(train.size() > 0 ? train.size() - 1 : 0,
                                    static_cast<std::size_t>(std::max(0, setup.calibration_trials)));
  const int folds = std::max(1, std::min(setup.calibration_folds, static_cast<int>(used)));
  std::vector<loc::PoseMode> best;
  std::vector<Se2> truth;
  for (int f = 0; f < folds; ++f) {
    std::vector<loc::TrainingGrasp> inner;
    std::vector<std::size_t> held;
    for (std::size_t k = 0; k < train.size(); ++k) {
      if (k < used && static_cast<int>(k % static_cast<std::size_t>(folds)) == f) {
        held.push_back(k);
        continue;
      }
      for (const auto& part : all[static_cast<std::size_t>(train[k])]) inner.push_back(part);
    }
    if (held.empty() || inner.empty()) continue;
    const auto model = loc::fit_model(setup.method, inner, setup.params, rng.next_u64());
    for (std::size_t k : held) {
      const auto i = static_cast<std::size_t>(train[k]);
      const loc::PoseEstimate e = loc::infer_pose(model, seen[i], rng.next_u64());
      if (!e.valid) continue;
      best.push_back(e.modes.front());
      truth.push_back(all[i].front().object_pose);
    }
  }
  if (best.empty()) return {};
  SpreadScale s = fit_spread_scales(best, truth, symmetry);
  s.folds = folds;
  return s;
}

// The seed of the inner calibration of a model of every grasp: a stream apart from the trials'.
std::uint64_t model_calibration_seed(std::uint64_t seed) {
  return Rng(seed).split(0x6d6f64656cULL).next_u64();
}

// One spread scale per calibration block: held-out group t belongs to block t % B, B = at most
// kCalibrationBlocks, and a block's scale comes from the inner cross-validation on the grasps of
// no group of that block. So every held-out grasp's scale was fitted without it, on its fold's
// training grasps only; a fold per block instead of a fold per group keeps leave-one-out at B
// inner cross-validations instead of one per grasp (PHOR's models made that 8 times the cost of
// the evaluation itself). With B or fewer groups (leave-ten-out) a block is one group.
constexpr std::size_t kCalibrationBlocks = 5;

std::vector<SpreadScale> calibration_block_scales(const std::vector<std::vector<loc::TrainingGrasp>>& all,
                                                  const std::vector<std::vector<loc::ObservedGrasp>>& seen,
                                                  const std::vector<std::vector<int>>& groups,
                                                  const LocalizationSetup& setup, double symmetry) {
  const std::size_t blocks = std::min(groups.size(), kCalibrationBlocks);
  std::vector<SpreadScale> scales;
  std::vector<char> in_block(all.size());
  for (std::size_t b = 0; b < blocks; ++b) {
    std::fill(in_block.begin(), in_block.end(), 0);
    for (std::size_t t = b; t < groups.size(); t += blocks) {
      for (int i : groups[t]) in_block[static_cast<std::size_t>(i)] = 1;
    }
    std::vector<int> train_positions;
    for (std::size_t i = 0; i < all.size(); ++i) {
      if (!in_block[i]) train_positions.push_back(static_cast<int>(i));
    }
    scales.push_back(inner_spread_scale(all, seen, train_positions, setup, symmetry,
                                        calibration_seed(setup.seed, static_cast<int>(b))));
  }
  return scales;
}

}  // namespace

SpreadScale model_spread_scale(const io::GraspDataset& data, const LocalizationSetup& setup) {
  const int n = static_cast<int>(data.grasps.size());
  if (setup.calibration_folds <= 0 || n < 2) return {};
  std::vector<std::vector<loc::TrainingGrasp>> all;
  std::vector<std::vector<loc::ObservedGrasp>> seen;
  std::vector<int> positions;
  for (int i = 0; i < n; ++i) {
    all.push_back(grasp_training_parts(data.grasps[static_cast<std::size_t>(i)], setup));
    seen.push_back(grasp_observed_parts(data.grasps[static_cast<std::size_t>(i)], setup));
    positions.push_back(i);
  }
  return inner_spread_scale(all, seen, positions, setup, deg_to_rad(data.symmetry_deg), model_calibration_seed(setup.seed));
}

LocalizationEvaluation evaluate_localization(const io::GraspDataset& data, const LocalizationSetup& setup,
                                             CrossValidation cv, int group_size) {
  const int n = static_cast<int>(data.grasps.size());
  if (n < 2) throw InputError("cross-validation needs at least 2 grasps; the dataset has " + std::to_string(n));
  for (const auto& g : data.grasps) true_pose_of(g);
  if (cv == CrossValidation::kLeaveOneOut) group_size = 1;
  if (group_size < 1 || group_size >= n) {
    throw InputError("leave-group-out: the group size must be 1 .. " + std::to_string(n - 1) +
                     " (grasps in the dataset minus one), got " + std::to_string(group_size));
  }
  std::vector<std::vector<int>> groups;
  if (cv == CrossValidation::kLeaveOneOut) {
    for (int i = 0; i < n; ++i) groups.push_back({i});
  } else {
    groups = leave_group_out_groups(n, group_size, setup.seed);
  }
  // Features once per grasp, shared by every fold.
  std::vector<std::vector<loc::TrainingGrasp>> all;
  std::vector<std::vector<loc::ObservedGrasp>> seen;
  all.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    all.push_back(grasp_training_parts(data.grasps[static_cast<std::size_t>(i)], setup));
    seen.push_back(grasp_observed_parts(data.grasps[static_cast<std::size_t>(i)], setup));
  }

  LocalizationEvaluation ev;
  ev.object = data.object;
  ev.method = setup.method;
  ev.cv = cv;
  ev.group_size = group_size;
  ev.grasp_count = n;
  const double symmetry = deg_to_rad(data.symmetry_deg);
  double sum_pos = 0.0, sum_ang = 0.0, sum_position_scale = 0.0, sum_angle_scale = 0.0;
  std::vector<char> held(static_cast<std::size_t>(n));
  const std::vector<SpreadScale> block_scales =
      setup.calibration_folds > 0 ? calibration_block_scales(all, seen, groups, setup, symmetry) : std::vector<SpreadScale>{};
  for (std::size_t t = 0; t < groups.size(); ++t) {
    const auto& group = groups[t];
    std::fill(held.begin(), held.end(), 0);
    for (int i : group) held[static_cast<std::size_t>(i)] = 1;
    std::vector<loc::TrainingGrasp> train;
    for (int i = 0; i < n; ++i) {
      if (held[static_cast<std::size_t>(i)]) continue;
      for (const auto& part : all[static_cast<std::size_t>(i)]) train.push_back(part);
    }
    const auto model = loc::fit_model(setup.method, train, setup.params, trial_seed(setup.seed, static_cast<int>(t), 0));
    const SpreadScale scale = setup.calibration_folds > 0 ? block_scales[t % block_scales.size()] : SpreadScale{};
    const Se2 ref = all[static_cast<std::size_t>(group.front())].front().object_pose;
    std::vector<loc::ObservedGrasp> observed;
    LocalizationTrial trial;
    for (int i : group) {
      const Se2 to_ref = ref * all[static_cast<std::size_t>(i)].front().object_pose.inverse();
      for (const auto& part : seen[static_cast<std::size_t>(i)]) observed.push_back({part.observations, to_ref * part.to_common});
      trial.grasp_indices.push_back(data.grasps[static_cast<std::size_t>(i)].index);
    }
    trial.truth = ref;
    trial.estimate = loc::infer_pose(model, observed, trial_seed(setup.seed, static_cast<int>(t), 1));
    const Se2 scored = trial.estimate.valid ? trial.estimate.pose : Se2::identity();
    if (!trial.estimate.valid) ++ev.failed;
    if (trial.estimate.valid) {
      add_to_calibration(ev.calibration_raw, trial.estimate.modes.front(), ref, symmetry);
      apply_spread_scale(trial.estimate, scale);
      add_to_calibration(ev.calibration, trial.estimate.modes.front(), ref, symmetry);
      sum_position_scale += scale.position;
      sum_angle_scale += scale.angle;
    }
    const loc::PoseError e = loc::pose_error(scored, ref, symmetry);
    trial.position_error_cm = e.position_m * kCmPerM;
    trial.angle_error_deg = rad_to_deg(e.angle_rad);
    sum_pos += trial.position_error_cm;
    sum_ang += trial.angle_error_deg;
    ev.trials.push_back(std::move(trial));
  }
  finish_calibration(ev.calibration);
  finish_calibration(ev.calibration_raw);
  if (ev.calibration.trials > 0) {
    ev.calibration.mean_position_scale = sum_position_scale / ev.calibration.trials;
    ev.calibration.mean_angle_scale = sum_angle_scale / ev.calibration.trials;
  }
  ev.mean_position_error_cm = sum_pos / static_cast<double>(ev.trials.size());
  ev.mean_angle_error_deg = sum_ang / static_cast<double>(ev.trials.size());
  return ev;
}

LocalizationTableRow localization_table_row(const io::GraspDataset& data, const LocalizationSetup& setup,
                                            int group_size) {
  const auto loo = evaluate_localization(data, setup, CrossValidation::kLeaveOneOut);
  const auto lgo = evaluate_localization(data, setup, CrossValidation::kLeaveGroupOut, group_size);
  LocalizationTableRow row;
  row.object = data.object;
  row.method = setup.method;
  row.loo_position_cm = loo.mean_position_error_cm;
  row.loo_angle_deg = loo.mean_angle_error_deg;
  row.l10o_position_cm = lgo.mean_position_error_cm;
  row.l10o_angle_deg = lgo.mean_angle_error_deg;
  return row;
}

}  // namespace tactus::tasks
