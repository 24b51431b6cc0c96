#include <gtest/gtest.h>

#include "algorithms/common/angles.hpp"
#include "algorithms/localization/synthetic.hpp"

namespace tactus::localization {
namespace {

TEST(Synthetic, ParabolicProfileAcrossATaperedAxis) {
  SyntheticTool t;
  t.capsules.push_back({{0.0, 0.0}, {0.1, 0.0}, 0.01, 0.02, 10.0, 30.0});
  const Se2 id;
  EXPECT_NEAR(synthetic_pressure_kpa(t, id, {0.0, 0.0}), 10.0, 1e-12);
  EXPECT_NEAR(synthetic_pressure_kpa(t, id, {0.05, 0.0}), 20.0, 1e-12);         // halfway: mean peak
  EXPECT_NEAR(synthetic_pressure_kpa(t, id, {0.05, 0.0075}), 20.0 * (1 - 0.25), 1e-12);  // half-width 1.5 cm
  EXPECT_EQ(synthetic_pressure_kpa(t, id, {0.05, 0.016}), 0.0);
  EXPECT_NEAR(synthetic_pressure_kpa(t, id, {-0.005, 0.0}), 10.0 * (1 - 0.25), 1e-12);    // rounded end
  // The object turned by 90 degrees and moved: the same profile in the hand plane.
  const Se2 pose{0.01, 0.02, deg_to_rad(90.0)};
  EXPECT_NEAR(synthetic_pressure_kpa(t, pose, {0.01, 0.07}), 20.0, 1e-12);
}

TEST(Synthetic, NoiseFreeImagesDrawNothingAndNoisyOnesAreSeeded) {
  const auto layout = SensorLayout::thesis_default();
  const SyntheticTool tool = synthetic_tool("tapered-handle");
  const Se2 pose{0.08, 0.0, 0.3};
  Rng a(1), b(1);
  const TactileImage clean = synthetic_image(tool, pose, layout, {}, a);
  EXPECT_EQ(a.next_u64(), b.next_u64());  // untouched
  EXPECT_GT(clean.pressure_kpa.maxCoeff(), 10.0);
  EXPECT_EQ(clean.pressure_kpa.minCoeff(), 0.0);
  Rng c(7), d(7);
  const TactileImage n1 = synthetic_image(tool, pose, layout, {0.5, 0.05}, c);
  const TactileImage n2 = synthetic_image(tool, pose, layout, {0.5, 0.05}, d);
  EXPECT_EQ(n1.pressure_kpa, n2.pressure_kpa);
  EXPECT_GT((n1.pressure_kpa - clean.pressure_kpa).norm(), 0.1);
  EXPECT_GE(n1.pressure_kpa.minCoeff(), 0.0);
}

TEST(Synthetic, RandomPosesKeepTheGripPointNearTheOrigin) {
  const SyntheticTool tool = synthetic_tool("knob-handle");
  Rng rng(3);
  for (int i = 0; i < 100; ++i) {
    const Se2 pose = random_grasp_pose(tool, rng);
    const Eigen::Vector2d grip = pose.apply(tool.grip_point_m);
    EXPECT_LE(std::abs(grip.x()), tool.offset_m + 1e-15);
    EXPECT_LE(std::abs(grip.y()), tool.offset_m + 1e-15);
  }
  EXPECT_THROW(synthetic_tool("teapot"), std::invalid_argument);
}

}  // namespace
}  // namespace tactus::localization
