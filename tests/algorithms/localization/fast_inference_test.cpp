// The fast paths of the voting inference (issue 20: fused frames within 5 ms) against their slow
// references: k-nearest neighbours by one bounded pass against a full sort, mean-shift steps over
// candidate lists against the full sum, and runs that join an end already found against runs
// that all go to convergence, on a fixed set of noisy synthetic grasps with five frames each.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

#include "algorithms/common/angles.hpp"
#include "algorithms/common/rng.hpp"
#include "algorithms/localization/kde_se2.hpp"
#include "algorithms/localization/mean_shift.hpp"
#include "algorithms/localization/nearest_neighbors.hpp"
#include "algorithms/localization/voting.hpp"
#include "scenes.hpp"

namespace tactus::localization {
namespace {

TEST(FastInference, BoundedNearestNeighbourPassEqualsAFullSortWithTiesByIndex) {
  // Integer-valued points repeat, so many distances tie exactly: the order must still be
  // (distance, index), as a full stable sort gives it.
  Rng rng(3);
  Eigen::MatrixXd pts(9, 500);
  for (Eigen::Index j = 0; j < pts.cols(); ++j) {
    for (int r = 0; r < 9; ++r) pts(r, j) = static_cast<double>(rng.below(3));
  }
  const NearestNeighbors nn(pts);
  std::vector<Neighbor> got;
  for (int q = 0; q < 50; ++q) {
    Eigen::VectorXd query(9);
    for (int r = 0; r < 9; ++r) query(r) = static_cast<double>(rng.below(3));
    for (int k : {1, 5, 17, 500, 600}) {
      nn.k_nearest(query, k, got);
      std::vector<int> order(500);
      std::iota(order.begin(), order.end(), 0);
      std::vector<double> d2(500);
      for (int j = 0; j < 500; ++j) d2[static_cast<std::size_t>(j)] = (pts.col(j) - query).squaredNorm();
      std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return d2[static_cast<std::size_t>(a)] < d2[static_cast<std::size_t>(b)]; });
      ASSERT_EQ(got.size(), static_cast<std::size_t>(std::min(k, 500)));
      for (std::size_t i = 0; i < got.size(); ++i) {
        EXPECT_EQ(got[i].index, order[i]) << "query " << q << ", k " << k << ", rank " << i;
        EXPECT_DOUBLE_EQ(got[i].distance, std::sqrt(d2[static_cast<std::size_t>(order[i])]));
      }
    }
  }
}

TEST(FastInference, MeanShiftStepOverCandidatesIsBitForBitTheFullStep) {
  Se2Kde kde(Se2Bandwidth{0.02, deg_to_rad(20.0)});
  Rng rng(11);
  for (int i = 0; i < 2000; ++i) {
    kde.add({rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3), rng.uniform(-kPi, kPi)}, rng.uniform(0.1, 2.0));
  }
  std::vector<std::uint32_t> cand;
  for (int q = 0; q < 200; ++q) {
    const Se2 at{rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3), rng.uniform(-kPi, kPi)};
    // A list taken up to one bandwidth away still holds every particle within the cutoff.
    const Se2 center{at.x + 0.01, at.y - 0.01, at.theta + deg_to_rad(10.0)};
    ASSERT_LE(kde.distance2(at, center), 1.0);
    kde.particles_within(center, kde.cutoff() + 1.0 + 1e-9, cand);
    EXPECT_TRUE(std::is_sorted(cand.begin(), cand.end()));
    EXPECT_LT(cand.size(), kde.size());
    const Se2 full = kde.mean_shift_step(at), fast = kde.mean_shift_step(at, cand);
    EXPECT_EQ(full.x, fast.x);
    EXPECT_EQ(full.y, fast.y);
    EXPECT_EQ(full.theta, fast.theta);
    EXPECT_EQ(kde.density(at), kde.density(at, cand));
  }
}

TEST(FastInference, JoiningFoundEndsGivesTheModesOfFullRuns) {
  // 30 training grasps; 8 held-out grasps seen in 5 noisy frames each, as --frames fuse gives
  // them. The reference runs every start to convergence (join_distance 0).
  const SyntheticTool tool = synthetic_tool("tapered-handle");
  const SyntheticNoise noise{0.5, 0.05};
  const auto train = test::random_grasps(tool, 30, 5, noise);
  VotingParams fast_params;
  VotingParams slow_params;
  slow_params.mean_shift.join_distance = 0.0;
  const VotingModel fast = fit_voting(train, fast_params), slow = fit_voting(train, slow_params);
  const auto layout = SensorLayout::thesis_default();
  int modes_compared = 0;
  for (int g = 0; g < 8; ++g) {
    Rng pose_rng(100 + static_cast<std::uint64_t>(g));
    const Se2 pose = random_grasp_pose(tool, pose_rng);
    std::vector<ObservedGrasp> frames;
    for (int f = 0; f < 5; ++f) {
      Rng rng = pose_rng.split(static_cast<std::uint64_t>(f));
      frames.push_back({extract_observations(synthetic_image(tool, pose, layout, noise, rng), FeatureParams{}),
                        Se2::identity()});
    }
    const PoseEstimate a = infer_voting(fast, frames), b = infer_voting(slow, frames);
    ASSERT_TRUE(b.valid);
    ASSERT_EQ(a.modes.size(), b.modes.size()) << "grasp " << g;
    for (std::size_t m = 0; m < a.modes.size(); ++m) {
      // Each mode's pose is its best converged run's end; joined runs end on an end already found,
      // so fewer runs converge and the best one can be another end of the same mode. Both stop
      // when a step moves less than 1e-4 bandwidths, on a density that is flat near the top (the
      // handle's axis): ends of one strong mode differ by hundredths of a millimetre and thousandths of a
      // degree, those of a weak, flat mode by up to millimetres.
      const bool strong = m < 2;
      const double pos_tol = strong ? 5e-5 : 0.005, ang_tol = deg_to_rad(strong ? 0.01 : 0.5);
      EXPECT_NEAR(a.modes[m].pose.x, b.modes[m].pose.x, pos_tol) << "grasp " << g << " mode " << m;
      EXPECT_NEAR(a.modes[m].pose.y, b.modes[m].pose.y, pos_tol) << "grasp " << g << " mode " << m;
      EXPECT_NEAR(angle_diff(a.modes[m].pose.theta, b.modes[m].pose.theta), 0.0, ang_tol) << "grasp " << g << " mode " << m;
      if (!strong) continue;
      EXPECT_NEAR(a.modes[m].score, b.modes[m].score, 1e-6 * b.modes[m].score);
      EXPECT_NEAR(a.modes[m].weight, b.modes[m].weight, 1e-3);
      EXPECT_NEAR((a.modes[m].covariance - b.modes[m].covariance).norm(), 0.0, 1e-3 * b.modes[m].covariance.norm());
      ++modes_compared;
    }
  }
  EXPECT_GE(modes_compared, 8);
}

TEST(FastInference, FrameWeightScalesEveryVoteOfThatFrame) {
  // The same frame given with weight 0.5 casts the same votes at half the weight: the modes'
  // poses and shares are unchanged (every weight halves), the total weight halves.
  const SyntheticTool tool = synthetic_tool("tapered-handle");
  const auto train = test::random_grasps(tool, 20, 6);
  const VotingModel model = fit_voting(train, {});
  const auto probe = test::random_grasps(tool, 1, 77).front();
  const PoseEstimate full = infer_voting(model, {{probe.observations, Se2::identity(), 1.0}});
  const PoseEstimate half = infer_voting(model, {{probe.observations, Se2::identity(), 0.5}});
  ASSERT_TRUE(full.valid);
  ASSERT_EQ(full.modes.size(), half.modes.size());
  EXPECT_NEAR(full.pose.x, half.pose.x, 1e-12);
  EXPECT_NEAR(full.modes.front().weight, half.modes.front().weight, 1e-12);
  // With a copy of it 30 cm away at half weight, the frame's own modes keep two thirds of their
  // share and the copy's modes, the same poses moved by 30 cm, get one third.
  const Se2 away{0.3, 0.0, 0.0};
  const PoseEstimate both =
      infer_voting(model, {{probe.observations, Se2::identity(), 1.0}, {probe.observations, away, 0.5}});
  EXPECT_EQ(both.vote_count, 2 * full.vote_count);
  const Se2 moved = away * full.pose;
  bool found_moved = false;
  ASSERT_FALSE(both.modes.empty());
  EXPECT_NEAR(both.modes.front().pose.x, full.pose.x, 1e-9);
  EXPECT_NEAR(both.modes.front().weight, full.modes.front().weight * 2.0 / 3.0, 1e-9);
  for (const auto& m : both.modes) {
    if (std::abs(m.pose.x - moved.x) < 1e-9 && std::abs(m.pose.y - moved.y) < 1e-9) {
      found_moved = true;
      EXPECT_NEAR(m.weight, full.modes.front().weight / 3.0, 1e-9);
    }
  }
  EXPECT_TRUE(found_moved);
}

}  // namespace
}  // namespace tactus::localization
