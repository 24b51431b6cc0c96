#include <gtest/gtest.h>

#include <cmath>

#include "algorithms/common/angles.hpp"
#include "algorithms/localization/pose_error.hpp"
#include "algorithms/localization/voting.hpp"
#include "scenes.hpp"

namespace tactus::localization {
namespace {

using test::alone;
using test::grasp_at;
using test::random_grasps;

Observation obs_at(double x, double y, double theta_deg, const Appearance& a) {
  Observation o;
  o.position_m = {x, y};
  o.theta = deg_to_rad(theta_deg);
  o.appearance_kpa = a;
  return o;
}

Appearance patch_1_to_9() {
  Appearance a;
  for (int i = 0; i < 9; ++i) a[i] = i + 1;
  return a;
}

TEST(Voting, RotatePatchTurnsContentCounterClockwise) {
  // Rows run along +y, columns along +x: content at (dx, dy) = (1, 0) (value 6) moves to (0, 1).
  const Appearance r = rotate_patch(patch_1_to_9(), 1);
  const double expected[9] = {7, 4, 1, 8, 5, 2, 9, 6, 3};
  for (int i = 0; i < 9; ++i) EXPECT_EQ(r[i], expected[i]) << i;
  EXPECT_EQ(rotate_patch(patch_1_to_9(), 4), patch_1_to_9());
  EXPECT_EQ(rotate_patch(rotate_patch(patch_1_to_9(), 1), 3), patch_1_to_9());
  EXPECT_EQ(rotate_patch(patch_1_to_9(), -1), rotate_patch(patch_1_to_9(), 3));
}

TEST(Voting, VotesFollowThePatchFrame) {
  // One training observation at (1, 2) cm, gradient at 90 degrees; object at (5, 2) cm, 30 deg.
  // Relative pose in the patch frame: R(-90)(4, 0) cm = (0, -4) cm, angle 30 - 90 = -60 degrees.
  const Appearance a = patch_1_to_9();
  VotingParams params;
  params.grid_rotations = 1;
  const VotingModel model = fit_voting({{{obs_at(0.01, 0.02, 90, a)}, {0.05, 0.02, deg_to_rad(30.0)}}}, params);
  ASSERT_EQ(model.size(), 1);
  EXPECT_NEAR(model.rel_position_m(0, 0), 0.0, 1e-15);
  EXPECT_NEAR(model.rel_position_m(1, 0), -0.04, 1e-15);
  EXPECT_NEAR(rad_to_deg(model.rel_theta[0]), -60.0, 1e-12);

  // A patch 0.5 kPa away in appearance at (-2, 0) cm with gradient at 180 degrees votes for
  // (-2, 0) + R(180)(0, -4) = (-2, 4) cm at 180 - 60 = 120 degrees, weight 1 / (0.5 + eps).
  Appearance b = a;
  b[4] += 0.5;
  Se2Kde votes(params.bandwidth);
  cast_votes(model, {obs_at(-0.02, 0.0, 180, b)}, Se2::identity(), votes);
  ASSERT_EQ(votes.size(), 1u);
  EXPECT_NEAR(votes.particle(0).x, -0.02, 1e-15);
  EXPECT_NEAR(votes.particle(0).y, 0.04, 1e-15);
  EXPECT_NEAR(rad_to_deg(votes.particle(0).theta), 120.0, 1e-12);
  EXPECT_NEAR(votes.weight(0), 1.0 / (0.5 + params.epsilon_kpa), 1e-12);

  // The thesis's hand-axes form transfers the offset unturned: (-2, 0) + (4, 0) cm at 30 deg.
  params.use_patch_orientation = false;
  const VotingModel hand = fit_voting({{{obs_at(0.01, 0.02, 90, a)}, {0.05, 0.02, deg_to_rad(30.0)}}}, params);
  Se2Kde hand_votes(params.bandwidth);
  cast_votes(hand, {obs_at(-0.02, 0.0, 180, b)}, Se2::identity(), hand_votes);
  EXPECT_NEAR(hand_votes.particle(0).x, 0.02, 1e-15);
  EXPECT_NEAR(hand_votes.particle(0).y, 0.0, 1e-15);
  EXPECT_NEAR(rad_to_deg(hand_votes.particle(0).theta), 30.0, 1e-12);
}

TEST(Voting, CastsKVotesPerPatchAndMapsThemToTheCommonFrame) {
  const auto grasps = random_grasps(synthetic_tool("tapered-handle"), 5, 3);
  VotingParams params;
  params.neighbors = 7;
  params.prior.from_training = false;  // every grid-rotated copy is stored
  const VotingModel model = fit_voting(grasps, params);
  std::size_t entries = 0;
  for (const auto& g : grasps) entries += g.observations.size();
  EXPECT_EQ(model.size(), static_cast<int>(4 * entries));  // 4 grid rotations
  Se2Kde own(params.bandwidth), moved(params.bandwidth);
  const Se2 to_common{0.03, -0.01, deg_to_rad(70.0)};
  cast_votes(model, grasps[0].observations, Se2::identity(), own);
  cast_votes(model, grasps[0].observations, to_common, moved);
  ASSERT_EQ(own.size(), 7 * grasps[0].observations.size());
  for (std::size_t i = 0; i < own.size(); ++i) {
    const Se2 expected = to_common * own.particle(i);
    EXPECT_NEAR(moved.particle(i).x, expected.x, 1e-12);
    EXPECT_NEAR(moved.particle(i).y, expected.y, 1e-12);
    EXPECT_NEAR(angle_diff(moved.particle(i).theta, expected.theta), 0.0, 1e-12);
    EXPECT_EQ(moved.weight(i), own.weight(i));
  }
}

TEST(Voting, RecoversATrainingGraspExactly) {
  // Noise-free: every patch of a training grasp finds itself at distance 0 and votes for the
  // true pose exactly; with K = 1 no other vote can pull the mode away.
  const auto grasps = random_grasps(synthetic_tool("tapered-handle"), 12, 11);
  VotingParams params;
  params.neighbors = 1;
  const VotingModel model = fit_voting(grasps, params);
  for (int i : {0, 5, 11}) {
    const PoseEstimate e = infer_voting(model, alone(grasps[static_cast<std::size_t>(i)]));
    ASSERT_TRUE(e.valid);
    const PoseError err = pose_error(e.pose, grasps[static_cast<std::size_t>(i)].object_pose, 0.0);
    EXPECT_LT(err.position_m, 1e-9) << i;
    EXPECT_LT(err.angle_rad, 1e-9) << i;
  }
}

// A compact asymmetric tool (tapered stub with a knob) that stays on one pad.
SyntheticTool stub_tool() {
  SyntheticTool t;
  t.name = "stub";
  t.capsules.push_back({{-0.06, 0.0}, {0.03, 0.0}, 0.010, 0.014, 15.0, 25.0});
  t.capsules.push_back({{0.03, 0.0}, {0.03, 0.0}, 0.018, 0.018, 30.0, 30.0});
  return t;
}

TEST(Voting, PatchFrameFormRecoversAQuarterTurnExactlyAndTheHandFormDoesNot) {
  // One 8 x 8 pad centred on the origin: a quarter turn about the origin maps the pad and its
  // cell centres onto themselves, so the turned object's image is the first image turned. Trained on the first
  // pose only, the patch-frame votes (with grid rotations) find the turned pose exactly; the
  // thesis's hand-axes offsets cannot.
  auto layout = std::make_shared<SensorLayout>();
  layout->pads.push_back(PadLayout::grid(8, 8, 0.02, 0.02, 0.0, 0.0));
  const SyntheticTool tool = stub_tool();
  const Se2 pose{0.01, -0.015, deg_to_rad(20.0)};
  const Se2 turned = test::turned_about_origin(pose, deg_to_rad(90.0));
  const auto train = grasp_at(tool, pose, layout);
  const auto test_grasp = grasp_at(tool, turned, layout);
  ASSERT_GE(train.observations.size(), 8u);

  // Without the reachable-angle prior: one training grasp at 20 degrees makes 110 unreachable.
  VotingParams patch;
  patch.neighbors = 1;
  patch.prior.from_training = false;
  const PoseEstimate e = infer_voting(fit_voting({train}, patch), alone(test_grasp));
  ASSERT_TRUE(e.valid);
  const PoseError err = pose_error(e.pose, turned, 0.0);
  EXPECT_LT(err.position_m, 1e-9);
  EXPECT_LT(err.angle_rad, 1e-9);

  VotingParams hand = patch;
  hand.use_patch_orientation = false;
  hand.grid_rotations = 1;
  const PoseEstimate h = infer_voting(fit_voting({train}, hand), alone(test_grasp));
  ASSERT_TRUE(h.valid);
  const PoseError herr = pose_error(h.pose, turned, 0.0);
  EXPECT_TRUE(herr.position_m > 0.01 || herr.angle_rad > deg_to_rad(20.0))
      << herr.position_m << " m, " << rad_to_deg(herr.angle_rad) << " deg";
}

TEST(Voting, GeneralizesToNewPosesOfNoiseFreeImages) {
  // 40 training grasps at random poses, 10 new ones. Documented tolerance: each within 1.5 cm
  // and 5 degrees, the means within 0.5 cm and 2 degrees.
  const SyntheticTool tool = synthetic_tool("tapered-handle");
  const auto train = random_grasps(tool, 40, 21);
  const auto tests = random_grasps(tool, 10, 22);
  const VotingModel model = fit_voting(train, VotingParams{});
  double sum_p = 0, sum_a = 0;
  for (const auto& g : tests) {
    const PoseEstimate e = infer_voting(model, alone(g));
    ASSERT_TRUE(e.valid);
    const PoseError err = pose_error(e.pose, g.object_pose, 0.0);
    EXPECT_LT(err.position_m, 0.015);
    EXPECT_LT(rad_to_deg(err.angle_rad), 5.0);
    sum_p += err.position_m;
    sum_a += rad_to_deg(err.angle_rad);
  }
  EXPECT_LT(sum_p / 10, 0.005);
  EXPECT_LT(sum_a / 10, 2.0);
}

TEST(Voting, SymmetricObjectShowsBothHalfTurnModes) {
  // A short stripe looks the same turned by half a turn; trained with labels over the full
  // circle, the votes split between the two angles and both appear among the first two modes
  // (tolerance 0.5 cm, 10 degrees: a 5 cm stripe on 2 cm cells pins the angle less well).
  SyntheticTool tool = synthetic_tool("tape");
  tool.angle_min_deg = -180.0;
  tool.angle_max_deg = 180.0;
  const auto train = random_grasps(tool, 40, 31);
  const auto tests = random_grasps(tool, 5, 32);
  const VotingModel model = fit_voting(train, VotingParams{});
  for (const auto& g : tests) {
    const PoseEstimate e = infer_voting(model, alone(g));
    ASSERT_GE(e.modes.size(), 2u);
    const Se2 flipped{g.object_pose.x, g.object_pose.y, wrap_angle(g.object_pose.theta + kPi)};
    bool truth = false, flip = false;
    for (std::size_t m = 0; m < 2; ++m) {
      const PoseError et = pose_error(e.modes[m].pose, g.object_pose, 0.0);
      const PoseError ef = pose_error(e.modes[m].pose, flipped, 0.0);
      truth = truth || (et.position_m < 0.005 && et.angle_rad < deg_to_rad(10.0));
      flip = flip || (ef.position_m < 0.005 && ef.angle_rad < deg_to_rad(10.0));
    }
    EXPECT_TRUE(truth && flip);
    EXPECT_GT(e.modes[1].score, 0.1 * e.modes[0].score);  // a real rival, not a stray vote
  }
}

TEST(Voting, IsDeterministic) {
  const auto grasps = random_grasps(synthetic_tool("knob-handle"), 10, 41, {0.5, 0.05});
  const VotingModel model = fit_voting(grasps, VotingParams{});
  const auto a = infer_voting(model, alone(grasps[2]));
  const auto b = infer_voting(fit_voting(grasps, VotingParams{}), alone(grasps[2]));
  ASSERT_EQ(a.modes.size(), b.modes.size());
  for (std::size_t i = 0; i < a.modes.size(); ++i) {
    EXPECT_EQ(a.modes[i].pose.x, b.modes[i].pose.x);
    EXPECT_EQ(a.modes[i].pose.theta, b.modes[i].pose.theta);
    EXPECT_EQ(a.modes[i].score, b.modes[i].score);
  }
}

TEST(Voting, NoObservationsGiveAnInvalidEstimate) {
  const auto grasps = random_grasps(synthetic_tool("tapered-handle"), 3, 1);
  const PoseEstimate e = infer_voting(fit_voting(grasps, VotingParams{}), {{{}, Se2::identity()}});
  EXPECT_FALSE(e.valid);
  EXPECT_TRUE(e.modes.empty());
}

TEST(Voting, RejectsBadParameters) {
  VotingParams p;
  p.grid_rotations = 3;
  EXPECT_THROW(fit_voting({}, p), std::invalid_argument);
  p.grid_rotations = 4;
  p.use_patch_orientation = false;
  EXPECT_THROW(fit_voting({}, p), std::invalid_argument);
  p = VotingParams{};
  p.neighbors = 0;
  EXPECT_THROW(fit_voting({}, p), std::invalid_argument);
}

}  // namespace
}  // namespace tactus::localization
