#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>

#include "algorithms/common/error.hpp"
#include "dataset_fixture.hpp"

namespace tactus {
namespace {

namespace loc = localization;
using tasks::CrossValidation;
using test::synthetic_dataset;

TEST(LocalizationEval, GroupsPartitionTheGraspsAndDependOnTheSeed) {
  const auto groups = tasks::leave_group_out_groups(40, 10, 7);
  ASSERT_EQ(groups.size(), 4u);
  std::set<int> seen;
  for (const auto& g : groups) {
    EXPECT_EQ(g.size(), 10u);
    EXPECT_TRUE(std::is_sorted(g.begin(), g.end()));
    seen.insert(g.begin(), g.end());
  }
  EXPECT_EQ(seen.size(), 40u);
  EXPECT_EQ(*seen.begin(), 0);
  EXPECT_EQ(*seen.rbegin(), 39);
  EXPECT_EQ(tasks::leave_group_out_groups(40, 10, 7), groups);
  EXPECT_NE(tasks::leave_group_out_groups(40, 10, 8), groups);
  const auto rest = tasks::leave_group_out_groups(23, 10, 1);
  ASSERT_EQ(rest.size(), 3u);
  EXPECT_EQ(rest[2].size(), 3u);  // the remainder forms the last group
}

TEST(LocalizationEval, PosesConvertBetweenCentimetresAndMetres) {
  const scene::InHandPose p{3.0, -4.0, 190.0};
  const Se2 s = tasks::pose_from_in_hand(p);
  EXPECT_NEAR(s.x, 0.03, 1e-15);
  EXPECT_NEAR(s.y, -0.04, 1e-15);
  EXPECT_NEAR(rad_to_deg(s.theta), -170.0, 1e-12);
  EXPECT_NEAR(tasks::in_hand_from_pose(s).angle_deg, -170.0, 1e-12);
}

TEST(LocalizationEval, LeaveOneOutOfNoiseFreeVotingIsAccurate) {
  const auto d = synthetic_dataset("tapered-handle", 30, 3);
  tasks::LocalizationSetup setup;
  const auto ev = tasks::evaluate_localization(d, setup, CrossValidation::kLeaveOneOut);
  EXPECT_EQ(ev.trials.size(), 30u);
  EXPECT_EQ(ev.group_size, 1);
  EXPECT_EQ(ev.failed, 0);
  double sum = 0;
  for (const auto& t : ev.trials) {
    ASSERT_EQ(t.grasp_indices.size(), 1u);
    const auto& truth = *d.grasps[static_cast<std::size_t>(t.grasp_indices[0])].true_pose;
    EXPECT_NEAR(tasks::in_hand_from_pose(t.truth).x_cm, truth.x_cm, 1e-9);
    // Each trial's error is the independent pose distance of its estimate.
    EXPECT_NEAR(t.position_error_cm, 100.0 * std::hypot(t.estimate.pose.x - t.truth.x, t.estimate.pose.y - t.truth.y), 1e-9);
    sum += t.position_error_cm;
  }
  EXPECT_NEAR(ev.mean_position_error_cm, sum / 30.0, 1e-12);
  EXPECT_LT(ev.mean_position_error_cm, 1.0);
  EXPECT_LT(ev.mean_angle_error_deg, 3.0);
}

TEST(LocalizationEval, LeaveTenOutCombinesTheGroupInItsFirstGraspsFrame) {
  const auto d = synthetic_dataset("knob-handle", 30, 4, {0.5, 0.05});
  tasks::LocalizationSetup setup;
  const auto ev = tasks::evaluate_localization(d, setup, CrossValidation::kLeaveGroupOut, 10);
  ASSERT_EQ(ev.trials.size(), 3u);
  for (const auto& t : ev.trials) {
    ASSERT_EQ(t.grasp_indices.size(), 10u);
    const auto& ref = *d.grasps[static_cast<std::size_t>(t.grasp_indices[0])].true_pose;
    EXPECT_NEAR(tasks::in_hand_from_pose(t.truth).angle_deg, ref.angle_deg, 1e-9);
    EXPECT_GT(t.estimate.observation_count, 150);  // ten grasps' observations
    EXPECT_LT(t.position_error_cm, 1.0);
    EXPECT_LT(t.angle_error_deg, 5.0);
  }
}

TEST(LocalizationEval, AngleErrorsRespectTheObjectSymmetry) {
  // The tape's images cannot tell a half turn; with symmetry_deg = 180 no error exceeds 90 deg,
  // while the same estimates scored without symmetry show the flips.
  SCOPED_TRACE("tape");
  auto d = synthetic_dataset("tape", 20, 5, {0.5, 0.05});
  tasks::LocalizationSetup setup;
  const auto sym = tasks::evaluate_localization(d, setup, CrossValidation::kLeaveOneOut);
  double max_sym = 0;
  for (const auto& t : sym.trials) max_sym = std::max(max_sym, t.angle_error_deg);
  EXPECT_LE(max_sym, 90.0);
  EXPECT_LT(sym.mean_angle_error_deg, 10.0);
  d.symmetry_deg = 0.0;
  for (auto& g : d.grasps) g.true_pose->angle_deg += 180.0;  // the same object, labelled flipped
  const auto flipped = tasks::evaluate_localization(d, setup, CrossValidation::kLeaveOneOut);
  EXPECT_GT(flipped.mean_angle_error_deg, 0.0);
  d.symmetry_deg = 180.0;
  const auto again = tasks::evaluate_localization(d, setup, CrossValidation::kLeaveOneOut);
  EXPECT_NEAR(again.mean_angle_error_deg, sym.mean_angle_error_deg, 1e-9);
}

TEST(LocalizationEval, GraspsWithoutObservationsFailAndAreScoredAtTheOrigin) {
  auto d = synthetic_dataset("tapered-handle", 8, 6);
  d.grasps[3].frames[0].pressure.pressure_kpa.setZero();
  tasks::LocalizationSetup setup;
  const auto ev = tasks::evaluate_localization(d, setup, CrossValidation::kLeaveOneOut);
  EXPECT_EQ(ev.failed, 1);
  const auto& t = ev.trials[3];
  EXPECT_FALSE(t.estimate.valid);
  EXPECT_NEAR(t.position_error_cm, std::hypot(d.grasps[3].true_pose->x_cm, d.grasps[3].true_pose->y_cm), 1e-9);
}

TEST(LocalizationEval, RejectsUnusableDatasets) {
  auto d = synthetic_dataset("tape", 5, 1);
  tasks::LocalizationSetup setup;
  EXPECT_THROW(tasks::evaluate_localization(d, setup, CrossValidation::kLeaveGroupOut, 5), InputError);
  d.grasps[2].true_pose.reset();
  try {
    tasks::evaluate_localization(d, setup, CrossValidation::kLeaveOneOut);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("grasp 2 has no true_pose"), std::string::npos);
  }
  d.grasps.resize(1);
  EXPECT_THROW(tasks::evaluate_localization(d, setup, CrossValidation::kLeaveOneOut), InputError);
}

TEST(LocalizationEval, TableRowRunsBothSchemesAndIsDeterministic) {
  const auto d = synthetic_dataset("knob-handle", 20, 8, {0.5, 0.05});
  tasks::LocalizationSetup setup;
  setup.method = loc::Method::kPhor;
  setup.params.phor.particles = 100;
  setup.params.phor.codebook_size = 8;
  setup.seed = 11;
  const auto a = tasks::localization_table_row(d, setup);
  const auto b = tasks::localization_table_row(d, setup);
  EXPECT_EQ(a.object, "knob-handle");
  EXPECT_EQ(a.method, loc::Method::kPhor);
  EXPECT_EQ(a.loo_position_cm, b.loo_position_cm);
  EXPECT_EQ(a.l10o_angle_deg, b.l10o_angle_deg);
  const auto loo = tasks::evaluate_localization(d, setup, CrossValidation::kLeaveOneOut);
  EXPECT_EQ(a.loo_angle_deg, loo.mean_angle_error_deg);
  EXPECT_GT(a.loo_position_cm, 0.0);
}

TEST(LocalizationEval, VotingSpreadCoversHeldOutErrorsAtAboutItsStatedRate) {
  // Leave-one-out on 40 noisy synthetic grasps of the tapered handle: how often the held-out
  // error lies within 1 and 2 reported standard deviations, pooled over x, y and angle. A
  // Gaussian gives 68 % and 95 %; a zero spread would give about 0 %, a spread far too wide
  // 100 % at one sigma already.
  const io::GraspDataset d = synthetic_dataset("tapered-handle", 40, 4, {0.5, 0.05});
  tasks::LocalizationSetup setup;
  const auto ev = tasks::evaluate_localization(d, setup, tasks::CrossValidation::kLeaveOneOut);
  const auto& c = ev.calibration;
  ASSERT_EQ(c.trials, 40);
  const double one = (c.x_1sd + c.y_1sd + c.angle_1sd) / (3.0 * c.trials);
  const double two = (c.x_2sd + c.y_2sd + c.angle_2sd) / (3.0 * c.trials);
  EXPECT_GT(one, 0.45);
  EXPECT_LT(one, 0.85);
  EXPECT_GT(two, 0.80);
  EXPECT_GE(c.position_2sd, c.position_1sd);
  EXPECT_GT(c.mean_weight, 0.0);
  EXPECT_LE(c.mean_weight, 1.0);
}

}  // namespace
}  // namespace tactus

namespace tactus {
namespace {

// |z| at the Gaussian's quantiles (i + 0.5) / n of |z| (1-D) or of the 2-D Mahalanobis distance,
// times `scale`: a spread `scale` times too narrow, without sampling noise.
std::vector<double> scaled_quantiles(int n, int dimension, double scale) {
  std::vector<double> v;
  for (int i = 0; i < n; ++i) {
    const double p = (i + 0.5) / n;
    // 2-D: P(r <= x) = 1 - exp(-x^2 / 2); 1-D: P(|z| <= x) = erf(x / sqrt 2), inverted by bisection.
    double x = 0.0;
    if (dimension == 2) {
      x = std::sqrt(-2.0 * std::log(1.0 - p));
    } else {
      double lo = 0.0, hi = 10.0;
      for (int it = 0; it < 100; ++it) {
        const double mid = 0.5 * (lo + hi);
        (std::erf(mid / std::sqrt(2.0)) < p ? lo : hi) = mid;
      }
      x = 0.5 * (lo + hi);
    }
    v.push_back(scale * x);
  }
  return v;
}

TEST(SpreadCalibration, FitsTheFactorBetweenErrorsAndAGaussianSpread) {
  for (int dim : {1, 2}) {
    for (double scale : {0.4, 1.0, 2.5}) {
      const double got = tasks::fit_spread_scale(scaled_quantiles(200, dim, scale), dim);
      EXPECT_NEAR(got, scale, 0.03 * scale) << "dimension " << dim << ", scale " << scale;
    }
  }
  // Nothing finite and positive to fit: no change. Infinite values (a singular spread with an
  // error off it) count as outside every level and pull the scale up.
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(tasks::fit_spread_scale({}, 2), 1.0);
  EXPECT_EQ(tasks::fit_spread_scale({0.0, inf}, 1), 1.0);
  auto with_inf = scaled_quantiles(100, 1, 1.0);
  for (int i = 0; i < 30; ++i) with_inf.push_back(inf);
  EXPECT_GT(tasks::fit_spread_scale(with_inf, 1), 1.2);
}

// Errors that change in their last bit (another build's rounding, a faster but equal-in-value
// inference) give the same factor: it is fitted between crossings, never on one.
TEST(SpreadCalibration, LastBitChangesOfTheErrorsLeaveTheFactor) {
  for (int dim : {1, 2}) {
    const std::vector<double> v = scaled_quantiles(40, dim, 1.7);
    std::vector<double> up = v, down = v;
    for (double& x : up) x = std::nextafter(x, 1e9);
    for (double& x : down) x = std::nextafter(x, 0.0);
    const double s = tasks::fit_spread_scale(v, dim);
    EXPECT_NEAR(tasks::fit_spread_scale(up, dim), s, 1e-12 * s) << "dimension " << dim;
    EXPECT_NEAR(tasks::fit_spread_scale(down, dim), s, 1e-12 * s) << "dimension " << dim;
  }
}

TEST(SpreadCalibration, ScalesPositionAndAngleBlocksOfEveryMode) {
  loc::PoseEstimate e;
  loc::PoseMode m;
  m.covariance << 4, 1, 2, 1, 9, 3, 2, 3, 16;
  e.modes = {m, m};
  tasks::apply_spread_scale(e, {2.0, 0.5, 10});
  for (const auto& mode : e.modes) {
    EXPECT_DOUBLE_EQ(mode.covariance(0, 0), 16.0);
    EXPECT_DOUBLE_EQ(mode.covariance(1, 0), 4.0);
    EXPECT_DOUBLE_EQ(mode.covariance(0, 2), 2.0);   // 2 * 2 * 0.5
    EXPECT_DOUBLE_EQ(mode.covariance(2, 2), 4.0);   // 16 * 0.25
  }
}

TEST(SpreadCalibration, HeldOutCoverageOfTheCalibratedSpreadIsNearAGaussiansOnNewGrasps) {
  // Leave-one-out on 40 noisy synthetic grasps of the tapered handle, each fold's scale fitted on
  // its 39 training grasps only. Held-out coverage at 1, 2 and 3 sd within 15 points of a
  // Gaussian's, pooled over x, y and angle, and for the 2-D position; the raw spread is reported
  // beside it, unscaled.
  const io::GraspDataset d = synthetic_dataset("tapered-handle", 40, 4, {0.5, 0.05});
  tasks::LocalizationSetup setup;
  const auto ev = tasks::evaluate_localization(d, setup, tasks::CrossValidation::kLeaveOneOut);
  const auto& c = ev.calibration;
  ASSERT_EQ(c.trials, 40);
  ASSERT_EQ(ev.calibration_raw.trials, 40);
  const double n = 3.0 * c.trials;
  const double axis[3] = {(c.x_1sd + c.y_1sd + c.angle_1sd) / n, (c.x_2sd + c.y_2sd + c.angle_2sd) / n,
                          (c.x_3sd + c.y_3sd + c.angle_3sd) / n};
  const double pos[3] = {static_cast<double>(c.position_1sd) / c.trials, static_cast<double>(c.position_2sd) / c.trials,
                         static_cast<double>(c.position_3sd) / c.trials};
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(axis[k], tasks::kGaussianCoverage1d[k], 0.15) << (k + 1) << " sd per axis";
    EXPECT_NEAR(pos[k], tasks::kGaussianCoverage2d[k], 0.15) << (k + 1) << " sd 2-D";
  }
  EXPECT_NE(c.mean_position_scale, 1.0);
  // The scale is the only difference between the two: sd ratio = the mean scale.
  EXPECT_GT(c.mean_sd_x_cm, 0.0);
  tasks::LocalizationSetup raw = setup;
  raw.calibration_folds = 0;
  const auto ev_raw = tasks::evaluate_localization(d, raw, tasks::CrossValidation::kLeaveOneOut);
  EXPECT_EQ(ev_raw.calibration.position_1sd, ev.calibration_raw.position_1sd);
  EXPECT_EQ(ev_raw.calibration.mean_position_scale, 1.0);
  EXPECT_EQ(ev_raw.mean_position_error_cm, ev.mean_position_error_cm);  // errors are untouched
}

}  // namespace
}  // namespace tactus
