#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "algorithms/common/angles.hpp"
#include "algorithms/localization/icp.hpp"
#include "algorithms/localization/kde_se2.hpp"
#include "algorithms/localization/mode_uncertainty.hpp"
#include "algorithms/localization/phor.hpp"
#include "algorithms/localization/voting.hpp"
#include "scenes.hpp"

namespace tactus::localization {
namespace {

using test::alone;
using test::random_grasps;

// A uniform 20 cm handle gripped at its middle: both ends lie beyond the 16 cm pads, so the
// image says where the handle's axis is but not where along it the hand holds it. The reference
// frame is at the middle, so an angle error does not move it across the axis (a frame far out
// along the handle, like the hammer's, would swing across with every degree).
SyntheticTool uniform_long_handle() {
  SyntheticTool t;
  t.name = "uniform-long-handle";
  t.capsules.push_back({{-0.10, 0.0}, {0.10, 0.0}, 0.012, 0.012, 20.0, 20.0});
  t.grip_point_m = {0.0, 0.0};
  t.angle_min_deg = -60.0;
  t.angle_max_deg = 60.0;
  return t;
}

// Variances of a mode's position along and across the handle axis at angle `axis`.
std::pair<double, double> along_across(const PoseMode& m, double axis) {
  const Eigen::Vector2d u(std::cos(axis), std::sin(axis)), v(-std::sin(axis), std::cos(axis));
  const Eigen::Matrix2d c = m.covariance.topLeftCorner<2, 2>();
  return {u.dot(c * u), v.dot(c * v)};
}

TEST(ModeUncertainty, ParticlesOfOneModeGiveTheirCovariancePlusTheKernel) {
  // Hand-computed: three unit-weight particles at x = -1, 0, 1 cm (y = 0, angle 0) around a mode
  // at the origin. Weighted mean 0, variance along x: (1 + 0 + 1) / 3 cm^2; y and angle: 0.
  const Se2Bandwidth h{0.01, deg_to_rad(10.0)};
  Se2Kde kde(h);
  kde.add({-0.01, 0.0, 0.0});
  kde.add({0.0, 0.0, 0.0});
  kde.add({0.01, 0.0, 0.0});
  std::vector<PoseMode> modes(1);
  attach_particle_uncertainty(kde, modes);
  EXPECT_DOUBLE_EQ(modes[0].weight, 1.0);
  EXPECT_NEAR(modes[0].covariance(0, 0), 2.0 / 3.0 * 1e-4 + 1e-4, 1e-12);
  EXPECT_NEAR(modes[0].covariance(1, 1), 1e-4, 1e-12);
  EXPECT_NEAR(modes[0].covariance(2, 2), h.angle_rad * h.angle_rad, 1e-12);
  EXPECT_NEAR(modes[0].covariance(0, 1), 0.0, 1e-15);
}

TEST(ModeUncertainty, VotesGiveTheStandardErrorOverTheirDistinctSites) {
  // The same three votes as above, as measurements: their variance along x is 2/3 cm^2 (no
  // kernel); from three distinct cell positions the mode's is a third of it, from one cell
  // (three frames of it) all of it.
  Se2Kde kde(Se2Bandwidth{0.01, deg_to_rad(10.0)});
  kde.add({-0.01, 0.0, 0.0});
  kde.add({0.0, 0.0, 0.0});
  kde.add({0.01, 0.0, 0.0});
  std::vector<PoseMode> three(1), one(1);
  attach_particle_uncertainty(kde, three, {0, 1, 2});
  attach_particle_uncertainty(kde, one, {4, 4, 4});
  EXPECT_NEAR(three[0].covariance(0, 0), 2.0 / 9.0 * 1e-4, 1e-15);
  EXPECT_NEAR(one[0].covariance(0, 0), 2.0 / 3.0 * 1e-4, 1e-15);
  EXPECT_NEAR(one[0].covariance(1, 1), 0.0, 1e-18);
  EXPECT_THROW(attach_particle_uncertainty(kde, one, {0, 1}), std::invalid_argument);
}

TEST(ModeUncertainty, EachParticleCountsForTheNearestModeAndFarOnesForNone) {
  const Se2Bandwidth h{0.01, deg_to_rad(10.0)};
  Se2Kde kde(h);  // cutoff 4 bandwidths
  kde.add({0.0, 0.0, 0.0}, 3.0);
  kde.add({0.10, 0.0, 0.0}, 1.0);
  kde.add({0.50, 0.0, 0.0}, 4.0);  // 40 bandwidths from both modes: in the total only
  std::vector<PoseMode> modes(2);
  modes[0].pose = {0.0, 0.0, 0.0};
  modes[1].pose = {0.10, 0.0, 0.0};
  attach_particle_uncertainty(kde, modes);
  EXPECT_DOUBLE_EQ(modes[0].weight, 3.0 / 8.0);
  EXPECT_DOUBLE_EQ(modes[1].weight, 1.0 / 8.0);
}

TEST(ModeUncertainty, ComposedAndInvertedCovariancesFollowTheLeverArm) {
  // Only the angle is uncertain (variance s2). A point 1 m along x from the pose moves 1 m per
  // radian across: its y variance is s2. The inverse (-R^T p, -theta) of a pose 1 m out along x
  // moves by (0, 1) m per radian too.
  const double s2 = 0.01;
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  cov(2, 2) = s2;
  const Eigen::Matrix3d composed = right_composed_covariance(cov, Se2::identity(), {1.0, 0.0, 0.0});
  EXPECT_NEAR(composed(0, 0), 0.0, 1e-15);
  EXPECT_NEAR(composed(1, 1), s2, 1e-15);
  EXPECT_NEAR(composed(1, 2), s2, 1e-15);
  const Eigen::Matrix3d inverted = inverse_covariance(cov, {1.0, 0.0, 0.0});
  EXPECT_NEAR(inverted(0, 0), 0.0, 1e-15);
  EXPECT_NEAR(inverted(1, 1), s2, 1e-15);
  EXPECT_NEAR(inverted(2, 2), s2, 1e-15);
  // Checked against the exact inverse of a slightly turned pose.
  const double d = 1e-6;
  const Se2 a = Se2{1.0, 0.0, 0.0}.inverse(), b = Se2{1.0, 0.0, d}.inverse();
  EXPECT_NEAR((b.y - a.y) / d, 1.0, 1e-5);
}

TEST(ModeUncertainty, VotingSpreadAlongAUniformHandleExceedsTheSpreadAcrossIt) {
  const SyntheticTool tool = uniform_long_handle();
  SyntheticNoise noise;
  noise.pressure_sd_kpa = 0.5;
  const auto train = random_grasps(tool, 30, 11, noise);
  const VotingModel model = fit_voting(train, VotingParams{});
  const auto held = random_grasps(tool, 5, 12, noise);
  for (const auto& g : held) {
    const PoseEstimate est = infer_voting(model, alone(g));
    ASSERT_TRUE(est.valid);
    const auto [along, across] = along_across(est.modes.front(), g.object_pose.theta);
    EXPECT_GT(along, 2.0 * across) << "along " << std::sqrt(along) * 100 << " cm, across " << std::sqrt(across) * 100;
    EXPECT_GT(est.modes.front().weight, 0.0);
    EXPECT_LE(est.modes.front().weight, 1.0);
  }
}

TEST(ModeUncertainty, IcpSpreadAlongAUniformHandleExceedsTheSpreadAcrossIt) {
  const SyntheticTool tool = uniform_long_handle();
  SyntheticNoise noise;
  noise.pressure_sd_kpa = 0.5;
  const auto train = random_grasps(tool, 30, 11, noise);
  const IcpModel model = fit_icp(train, IcpParams{});
  const auto held = random_grasps(tool, 5, 12, noise);
  for (const auto& g : held) {
    const PoseEstimate est = infer_icp(model, alone(g));
    ASSERT_TRUE(est.valid);
    const auto [along, across] = along_across(est.modes.front(), g.object_pose.theta);
    // A match slides at most over its neighbourhood (2 cm), so the ratio is bounded: > 1, about 1.9 here.
    EXPECT_GT(along, 1.3 * across) << "along " << std::sqrt(along) * 100 << " cm, across " << std::sqrt(across) * 100;
    double weights = 0.0;
    for (const auto& m : est.modes) weights += m.weight;
    EXPECT_NEAR(weights, 1.0, 1e-12);  // every start ends in one mode
  }
}

TEST(ModeUncertainty, PhorSpreadAlongAUniformHandleExceedsTheSpreadAcrossIt) {
  const SyntheticTool tool = uniform_long_handle();
  SyntheticNoise noise;
  noise.pressure_sd_kpa = 0.5;
  const auto train = random_grasps(tool, 20, 11, noise);
  PhorParams p;
  p.particles = 300;
  Rng fit_rng(3);
  const PhorModel model = fit_phor(train, p, fit_rng);
  const auto held = random_grasps(tool, 3, 12, noise);
  for (const auto& g : held) {
    Rng rng(4);
    const PoseEstimate est = infer_phor(model, alone(g), rng);
    ASSERT_TRUE(est.valid);
    const auto [along, across] = along_across(est.modes.front(), g.object_pose.theta);
    EXPECT_GT(along, across) << "along " << std::sqrt(along) * 100 << " cm, across " << std::sqrt(across) * 100;
  }
}

}  // namespace
}  // namespace tactus::localization
