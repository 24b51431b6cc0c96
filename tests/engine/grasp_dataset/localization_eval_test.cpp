#include <gtest/gtest.h>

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
