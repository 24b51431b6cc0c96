#include <gtest/gtest.h>

#include "algorithms/common/angles.hpp"
#include "algorithms/localization/icp.hpp"
#include "algorithms/localization/pose_error.hpp"
#include "scenes.hpp"

namespace tactus::localization {
namespace {

using test::alone;
using test::random_grasps;

// An asymmetric cloud (an L of cells with distinct appearances) as one training grasp at the
// identity pose, so the model cloud is the cloud itself.
TrainingGrasp l_shape() {
  TrainingGrasp g;
  const double pts[][2] = {{0, 0}, {0.02, 0}, {0.04, 0}, {0.06, 0}, {0, 0.02}, {0, 0.04}, {0.02, 0.02}};
  for (int i = 0; i < 7; ++i) {
    Observation o;
    o.position_m = {pts[i][0], pts[i][1]};
    o.appearance_kpa.setConstant(5.0 + i);
    g.observations.push_back(o);
  }
  g.object_pose = Se2::identity();
  return g;
}

std::vector<Observation> moved(const std::vector<Observation>& obs, const Se2& t) {
  std::vector<Observation> out;
  for (const auto& o : obs) out.push_back(transformed(o, t));
  return out;
}

TEST(Icp, IdentityStartRecoversASmallMotionExactly) {
  const TrainingGrasp g = l_shape();
  IcpParams p;
  p.init = IcpInit::kIdentity;
  const IcpModel model = fit_icp({g}, p);
  const Se2 motion{0.004, -0.003, deg_to_rad(6.0)};  // the object as seen now
  const IcpAlignment al = icp_align(model, moved(g.observations, motion), Se2::identity());
  // The alignment maps the observed cloud back onto the model: T = motion^-1.
  const Se2 expect = motion.inverse();
  EXPECT_NEAR(al.hand_to_object.x, expect.x, 1e-12);
  EXPECT_NEAR(al.hand_to_object.y, expect.y, 1e-12);
  EXPECT_NEAR(angle_diff(al.hand_to_object.theta, expect.theta), 0.0, 1e-12);
  EXPECT_NEAR(al.mean_distance_cm, 0.0, 1e-9);

  const PoseEstimate e = infer_icp(model, {{moved(g.observations, motion), Se2::identity()}});
  ASSERT_TRUE(e.valid);
  EXPECT_LT(pose_error(e.pose, motion, 0.0).position_m, 1e-12);
  EXPECT_EQ(e.score_name, "mean_residual_cm");
}

TEST(Icp, MultistartFindsALargeRotationThatTheIdentityStartMisses) {
  // Starts around the whole circle: without the reachable-angle prior (one training grasp at 0
  // degrees would make 150 degrees unreachable; see the prior's own tests below).
  const TrainingGrasp g = l_shape();
  IcpParams p;
  p.init = IcpInit::kMultiStart;
  p.prior.from_training = false;
  const IcpModel model = fit_icp({g}, p);
  const Se2 motion{0.03, 0.05, deg_to_rad(150.0)};
  const PoseEstimate e = infer_icp(model, {{moved(g.observations, motion), Se2::identity()}});
  ASSERT_TRUE(e.valid);
  const PoseError err = pose_error(e.pose, motion, 0.0);
  EXPECT_LT(err.position_m, 1e-9);
  EXPECT_LT(err.angle_rad, 1e-9);
  EXPECT_NEAR(e.modes.front().score, 0.0, 1e-9);
  EXPECT_GE(e.modes.size(), 2u);  // other starts end in worse local optima, ranked after it

  IcpParams id = p;
  id.init = IcpInit::kIdentity;
  const PoseEstimate f = infer_icp(fit_icp({g}, id), {{moved(g.observations, motion), Se2::identity()}});
  EXPECT_GT(f.modes.front().score, 0.1);  // stuck: residual of whole centimetres
}

TEST(Icp, ModelPointsAreInTheObjectFrame) {
  const TrainingGrasp g{l_shape().observations, Se2{0.1, 0.0, deg_to_rad(90.0)}};
  const IcpModel model = fit_icp({g}, IcpParams{});
  // (0.02, 0) in the hand is, in an object frame at (0.1, 0) turned by 90 deg, (0, 0.08).
  EXPECT_NEAR(model.points_m(0, 1), 0.0, 1e-15);
  EXPECT_NEAR(model.points_m(1, 1), 0.08, 1e-15);
}

TEST(Icp, RecoversATrainingGraspOfTheSyntheticToolExactly) {
  const auto grasps = random_grasps(synthetic_tool("knob-handle"), 8, 5);
  const IcpModel model = fit_icp(grasps, IcpParams{});
  const PoseEstimate e = infer_icp(model, alone(grasps[3]));
  ASSERT_TRUE(e.valid);
  const PoseError err = pose_error(e.pose, grasps[3].object_pose, 0.0);
  EXPECT_LT(err.position_m, 1e-9);
  EXPECT_LT(err.angle_rad, 1e-9);
}

TEST(Icp, CombinedGroupsUseTheirCommonFrame) {
  // Two views of the L at different poses, each mapped to the first view's frame: one estimate,
  // the first view's pose.
  const TrainingGrasp g = l_shape();
  const IcpModel model = fit_icp({g}, IcpParams{});
  const Se2 a{0.01, 0.02, deg_to_rad(40.0)}, b{-0.02, 0.0, deg_to_rad(-100.0)};
  const PoseEstimate e = infer_icp(model, {{moved(g.observations, a), Se2::identity()},
                                           {moved(g.observations, b), a * b.inverse()}});
  ASSERT_TRUE(e.valid);
  EXPECT_LT(pose_error(e.pose, a, 0.0).position_m, 1e-9);
  EXPECT_EQ(e.observation_count, 14);
}

TEST(Icp, StopsAtTheIterationCap) {
  const TrainingGrasp g = l_shape();
  IcpParams p;
  p.max_iterations = 1;
  const IcpModel model = fit_icp({g}, p);
  const IcpAlignment al = icp_align(model, moved(g.observations, {0.004, 0.0, 0.1}), Se2::identity());
  EXPECT_EQ(al.iterations, 1);
}

}  // namespace
}  // namespace tactus::localization
