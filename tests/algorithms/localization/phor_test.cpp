#include <gtest/gtest.h>

#include "algorithms/common/angles.hpp"
#include "algorithms/localization/kmeans.hpp"
#include "algorithms/localization/phor.hpp"
#include "algorithms/localization/pose_error.hpp"
#include "scenes.hpp"

namespace tactus::localization {
namespace {

using test::random_grasps;

TEST(KMeans, SeparatesTwoClustersAndIsSeeded) {
  Eigen::MatrixXd data(2, 6);
  data << 0, 0.1, 0.2, 10, 10.1, 10.2,
          0, 0.1, 0.0, 5, 5.1, 5.0;
  Rng a(1), b(1);
  const KMeansResult r = kmeans(data, 2, a);
  const KMeansResult s = kmeans(data, 2, b);
  EXPECT_EQ(r.labels, s.labels);
  EXPECT_EQ(r.labels[0], r.labels[1]);
  EXPECT_EQ(r.labels[0], r.labels[2]);
  EXPECT_EQ(r.labels[3], r.labels[5]);
  EXPECT_NE(r.labels[0], r.labels[3]);
  const int c = r.labels[3];
  EXPECT_NEAR(r.centers(0, c), 10.1, 1e-12);
  EXPECT_NEAR(r.centers(1, c), 5.0333333333333333, 1e-12);
}

TEST(KMeans, NeverMoreClustersThanDistinctPoints) {
  Eigen::MatrixXd data(1, 4);
  data << 1, 1, 2, 2;
  Rng rng(3);
  const KMeansResult r = kmeans(data, 5, rng);
  EXPECT_EQ(r.centers.cols(), 2);
}

TEST(Phor, AveragePoseTakesTheShortWayRound) {
  const Se2 m = average_pose({0, 0, deg_to_rad(170.0)}, {0.02, 0.04, deg_to_rad(-170.0)});
  EXPECT_NEAR(m.x, 0.01, 1e-15);
  EXPECT_NEAR(m.y, 0.02, 1e-15);
  EXPECT_NEAR(std::abs(rad_to_deg(m.theta)), 180.0, 1e-9);
}

TEST(Phor, TreePairsEveryFeatureUpToOneTop) {
  const auto grasps = random_grasps(synthetic_tool("tapered-handle"), 10, 2);
  for (int k : {1, 2, 5, 8}) {
    PhorParams p;
    p.codebook_size = k;
    p.particles = 50;
    Rng rng(4);
    const PhorModel m = fit_phor(grasps, p, rng);
    EXPECT_EQ(m.primitive_count(), k);
    EXPECT_EQ(static_cast<int>(m.nodes.size()), 2 * k - 1);  // k - 1 pairings
    EXPECT_NO_THROW(validate_phor_model(m));
    EXPECT_EQ(m.nodes.back().parent, -1);
    for (int i = 0; i + 1 < static_cast<int>(m.nodes.size()); ++i) {
      EXPECT_EQ(m.nodes[static_cast<std::size_t>(i)].to_parent.size(), 50u);
    }
  }
}

TEST(Phor, ValidationNamesBrokenTrees) {
  const auto grasps = random_grasps(synthetic_tool("tapered-handle"), 4, 2);
  PhorParams p;
  p.codebook_size = 4;
  p.particles = 20;
  Rng rng(4);
  PhorModel m = fit_phor(grasps, p, rng);
  PhorModel bad = m;
  bad.nodes[5].children = {6};
  EXPECT_THROW(validate_phor_model(bad), std::invalid_argument);
  bad = m;
  bad.nodes[0].to_parent.clear();
  EXPECT_THROW(validate_phor_model(bad), std::invalid_argument);
  bad = m;
  bad.codebook_kpa.resize(8, 4);
  EXPECT_THROW(validate_phor_model(bad), std::invalid_argument);
}

// The whole training scene, seen at a new pose: every training grasp's observations mapped by
// the motion that takes its object pose to `pose`. The observation potentials then hold the same
// poses the model was built from, so the estimate is off only by sampling noise.
std::vector<ObservedGrasp> training_scene_at(const std::vector<TrainingGrasp>& grasps, const Se2& pose) {
  std::vector<ObservedGrasp> out;
  for (const auto& g : grasps) out.push_back({g.observations, pose * g.object_pose.inverse()});
  return out;
}

TEST(Phor, RecoversTheTrainingSceneAtANewPose) {
  // Noise-free images; documented tolerance for this sampling method: 0.5 cm and 3 degrees (the
  // draws of the correction's and of this inference differ; measured 0.17 cm, 1.5 degrees).
  const auto grasps = random_grasps(synthetic_tool("tapered-handle"), 20, 8);
  Rng fit_rng(1);
  const PhorModel model = fit_phor(grasps, PhorParams{}, fit_rng);
  for (const Se2& pose : {Se2{0.02, -0.01, deg_to_rad(40.0)}, Se2{-0.05, 0.03, deg_to_rad(-135.0)},
                          Se2{0.0, 0.0, deg_to_rad(179.0)}}) {
    Rng rng(2);
    const PoseEstimate e = infer_phor(model, training_scene_at(grasps, pose), rng);
    ASSERT_TRUE(e.valid);
    const PoseError err = pose_error(e.pose, pose, 0.0);
    EXPECT_LT(err.position_m, 0.005) << rad_to_deg(pose.theta);
    EXPECT_LT(rad_to_deg(err.angle_rad), 3.0) << rad_to_deg(pose.theta);
  }
}

TEST(Phor, RecoversASingleGraspMovedRigidlyExactly) {
  // One training grasp: every appearance is its own codebook entry, each primitive a single
  // pose, so the messages carry no spread and the moved scene gives the moved pose, up to the
  // mean-shift stopping tolerance (1e-4 bandwidths).
  const auto grasps = random_grasps(synthetic_tool("knob-handle"), 1, 12);
  Rng fit_rng(1);
  const PhorModel model = fit_phor(grasps, PhorParams{}, fit_rng);
  for (const Se2& pose : {Se2{0.03, 0.01, deg_to_rad(-60.0)}, Se2{-0.02, -0.04, deg_to_rad(170.0)}}) {
    Rng rng(3);
    const PoseEstimate e = infer_phor(model, training_scene_at(grasps, pose), rng);
    ASSERT_TRUE(e.valid);
    const PoseError err = pose_error(e.pose, pose, 0.0);
    EXPECT_LT(err.position_m, 1e-4);
    EXPECT_LT(err.angle_rad, 1e-5);
  }
}

TEST(Phor, SameSeedSameResult) {
  const auto grasps = random_grasps(synthetic_tool("knob-handle"), 8, 9, {0.5, 0.05});
  PhorParams p;
  p.particles = 100;
  Rng f1(3), f2(3);
  const PhorModel m1 = fit_phor(grasps, p, f1), m2 = fit_phor(grasps, p, f2);
  EXPECT_EQ(m1.correction.x, m2.correction.x);
  Rng i1(5), i2(5), i3(6);
  const auto a = infer_phor(m1, test::alone(grasps[0]), i1);
  const auto b = infer_phor(m2, test::alone(grasps[0]), i2);
  const auto c = infer_phor(m1, test::alone(grasps[0]), i3);
  ASSERT_TRUE(a.valid);
  EXPECT_EQ(a.pose.x, b.pose.x);
  EXPECT_EQ(a.pose.theta, b.pose.theta);
  EXPECT_NE(a.pose.x, c.pose.x);  // a different seed draws different particles
}

TEST(Phor, NoObservationsGiveAnInvalidEstimate) {
  const auto grasps = random_grasps(synthetic_tool("tapered-handle"), 3, 1);
  PhorParams p;
  p.particles = 20;
  Rng rng(1);
  const PhorModel m = fit_phor(grasps, p, rng);
  const PoseEstimate e = infer_phor(m, {{{}, Se2::identity()}}, rng);
  EXPECT_FALSE(e.valid);
}

}  // namespace
}  // namespace tactus::localization
