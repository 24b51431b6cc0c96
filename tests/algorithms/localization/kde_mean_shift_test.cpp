#include <gtest/gtest.h>

#include <cmath>

#include "algorithms/common/angles.hpp"
#include "algorithms/localization/kde_se2.hpp"
#include "algorithms/localization/mean_shift.hpp"

namespace tactus::localization {
namespace {

const Se2Bandwidth kH{0.01, deg_to_rad(10.0)};

TEST(KdeSe2, AngularDistanceIsTheSmallestAngle) {
  const Se2Kde kde(kH);
  const Se2 a{0, 0, deg_to_rad(359.0)}, b{0, 0, deg_to_rad(1.0)};
  EXPECT_NEAR(kde.distance2(a, b), std::pow(2.0 / 10.0, 2), 1e-12);
  EXPECT_NEAR(kde.distance2({0.01, 0.0, 0.0}, {0.0, 0.0, 0.0}), 1.0, 1e-12);
}

TEST(KdeSe2, DensityIsTheNormalizedKernelSum) {
  Se2Kde kde(kH);
  kde.add({0, 0, 0}, 3.0);
  kde.add({0.01, 0, deg_to_rad(10.0)}, 1.0);
  // At the first particle: (3 * 1 + 1 * exp(-(1 + 1) / 2)) / 4.
  EXPECT_NEAR(kde.density({0, 0, 0}), (3.0 + std::exp(-1.0)) / 4.0, 1e-12);
  EXPECT_NEAR(std::exp(kde.log_density({0, 0, 0})), (3.0 + std::exp(-1.0)) / 4.0, 1e-12);
  // Far away: log_density still finite while density is cut off.
  EXPECT_EQ(kde.density({1.0, 0, 0}), 0.0);
  // The second particle is nearer: u^2 = 99^2 + 1; the first (u^2 = 100^2) adds exp(-99) less.
  EXPECT_NEAR(kde.log_density({1.0, 0, 0}), -0.5 * (99.0 * 99.0 + 1.0) - std::log(4.0), 1e-9);
}

TEST(MeanShift, ModeAcrossTheWrapIsAtZeroNotAtHalfATurn) {
  // Votes at 359 and 1 degree: a naive average of angles would give 180 degrees.
  Se2Kde kde(kH);
  kde.add({0.02, 0.01, deg_to_rad(359.0)});
  kde.add({0.02, 0.01, deg_to_rad(1.0)});
  const Se2 m = mean_shift(kde, kde.particle(0), MeanShiftParams{});
  EXPECT_NEAR(std::abs(angle_diff(m.theta, 0.0)), 0.0, 1e-6);
  EXPECT_NEAR(m.x, 0.02, 1e-12);
  EXPECT_NEAR(m.y, 0.01, 1e-12);
}

TEST(MeanShift, ConvergesToTheWeightedMeanOfATightCluster) {
  // Within a cluster much smaller than the bandwidth the kernel is ~1 at the mode, so the mode is
  // close to the weighted mean; the fixed point satisfies the update exactly.
  Se2Kde kde(kH);
  kde.add({0.000, 0.000, deg_to_rad(179.0)}, 1.0);
  kde.add({0.001, 0.000, deg_to_rad(-179.0)}, 1.0);
  kde.add({0.000, 0.002, deg_to_rad(179.5)}, 2.0);
  const Se2 m = mean_shift(kde, kde.particle(0), MeanShiftParams{});
  EXPECT_NEAR(m.x, 0.00025, 2e-5);
  EXPECT_NEAR(m.y, 0.001, 2e-5);
  EXPECT_NEAR(angle_diff(m.theta, deg_to_rad(179.75)), 0.0, deg_to_rad(0.1));
  const Se2 again = kde.mean_shift_step(m);
  EXPECT_NEAR(kde.distance2(again, m), 0.0, 1e-8);
}

TEST(MeanShift, FindsBothModesOfATwoModeVoteSetRankedByWeight) {
  // Two clusters half a turn apart (the ambiguity of a long symmetric handle), the first with
  // twice the weight.
  Se2Kde kde(kH);
  Rng rng(5);
  for (int i = 0; i < 40; ++i) {
    kde.add({0.05 + 0.002 * rng.normal(), 0.02 + 0.002 * rng.normal(), deg_to_rad(30.0 + 2.0 * rng.normal())}, 2.0);
    kde.add({-0.01 + 0.002 * rng.normal(), 0.03 + 0.002 * rng.normal(), deg_to_rad(-150.0 + 2.0 * rng.normal())}, 1.0);
  }
  const auto modes = find_modes(kde, MeanShiftParams{});
  ASSERT_EQ(modes.size(), 2u);
  EXPECT_NEAR(modes[0].pose.x, 0.05, 0.002);
  EXPECT_NEAR(modes[0].pose.y, 0.02, 0.002);
  EXPECT_NEAR(rad_to_deg(angle_diff(modes[0].pose.theta, deg_to_rad(30.0))), 0.0, 2.0);
  EXPECT_NEAR(modes[1].pose.x, -0.01, 0.002);
  EXPECT_NEAR(rad_to_deg(angle_diff(modes[1].pose.theta, deg_to_rad(-150.0))), 0.0, 2.0);
  // Tight clusters far apart: each mode's density is about its cluster's share of the weight.
  EXPECT_NEAR(modes[0].score / modes[1].score, 2.0, 0.3);
  EXPECT_GT(modes[0].score, modes[1].score);
  EXPECT_EQ(modes[0].support + modes[1].support, static_cast<int>(mean_shift_starts(kde, MeanShiftParams{}).size()));
}

TEST(MeanShift, StartsSkipNearDuplicatesButKeepWeakDistantVotes) {
  Se2Kde kde(kH);
  kde.add({0, 0, 0}, 5.0);
  kde.add({0.001, 0, 0}, 4.0);  // within half a bandwidth of the first: no start of its own
  kde.add({0.1, 0, 0}, 0.1);    // weak but far: gets a start
  MeanShiftParams p;
  const auto starts = mean_shift_starts(kde, p);
  ASSERT_EQ(starts.size(), 2u);
  EXPECT_EQ(starts[0], 0u);
  EXPECT_EQ(starts[1], 2u);
  p.max_starts = 1;
  EXPECT_EQ(mean_shift_starts(kde, p).size(), 1u);
  p.max_starts = 0;
  p.start_spacing = 0.0;
  EXPECT_EQ(mean_shift_starts(kde, p).size(), 3u);
}

TEST(KdeSe2, SamplingIsSeededAndFollowsTheWeights) {
  Se2Kde kde(kH);
  kde.add({0, 0, 0}, 1.0);
  kde.add({1, 0, 0}, 3.0);
  Rng a(9), b(9);
  int second = 0;
  for (int i = 0; i < 4000; ++i) {
    const Se2 s = kde.sample(a);
    const Se2 t = kde.sample(b);
    ASSERT_EQ(s.x, t.x);
    ASSERT_EQ(s.theta, t.theta);
    if (s.x > 0.5) ++second;
  }
  EXPECT_NEAR(second / 4000.0, 0.75, 0.03);
}

TEST(KdeSe2, EmptyDensityHasNoModes) {
  const Se2Kde kde(kH);
  EXPECT_TRUE(find_modes(kde, MeanShiftParams{}).empty());
  EXPECT_EQ(kde.density({0, 0, 0}), 0.0);
}

}  // namespace
}  // namespace tactus::localization
