#include "engine/tasks/localization_eval.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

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
      for (int f : stages[s].frames) {
        out.push_back({loc::extract_observations(grasp.frames[static_cast<std::size_t>(f)].pressure, setup.features),
                       to_first});
      }
    } else if (setup.frames == io::FrameChoice::kLast) {
      out.push_back({loc::extract_observations(grasp.frames[static_cast<std::size_t>(stages[s].frames.back())].pressure,
                                               setup.features),
                     to_first});
    } else {
      out.push_back({loc::extract_observations(io::stage_image(grasp, stages[s]), setup.features), to_first});
    }
  }
  return out;
}

void add_to_calibration(UncertaintyCalibration& c, const loc::PoseMode& best, const Se2& truth, double symmetry_rad) {
  double da = angle_diff(best.pose.theta, truth.theta);
  if (symmetry_rad > 0.0) {
    // The signed difference to the nearest symmetric copy of the truth.
    da = da - symmetry_rad * std::round(da / symmetry_rad);
  }
  const Eigen::Vector3d e(best.pose.x - truth.x, best.pose.y - truth.y, da);
  const Eigen::Vector3d sd = best.covariance.diagonal().cwiseMax(0.0).cwiseSqrt();
  auto within = [&](int axis, double k) { return std::abs(e(axis)) <= k * sd(axis) ? 1 : 0; };
  ++c.trials;
  c.x_1sd += within(0, 1.0);
  c.x_2sd += within(0, 2.0);
  c.y_1sd += within(1, 1.0);
  c.y_2sd += within(1, 2.0);
  c.angle_1sd += within(2, 1.0);
  c.angle_2sd += within(2, 2.0);
  const double m2 = loc::position_mahalanobis2(best, e.head<2>());
  c.position_1sd += m2 <= 1.0 ? 1 : 0;
  c.position_2sd += m2 <= 4.0 ? 1 : 0;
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
  double sum_pos = 0.0, sum_ang = 0.0;
  std::vector<char> held(static_cast<std::size_t>(n));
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
    if (trial.estimate.valid) add_to_calibration(ev.calibration, trial.estimate.modes.front(), ref, symmetry);
    const loc::PoseError e = loc::pose_error(scored, ref, symmetry);
    trial.position_error_cm = e.position_m * kCmPerM;
    trial.angle_error_deg = rad_to_deg(e.angle_rad);
    sum_pos += trial.position_error_cm;
    sum_ang += trial.angle_error_deg;
    ev.trials.push_back(std::move(trial));
  }
  finish_calibration(ev.calibration);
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
