#include <gtest/gtest.h>

#include <cmath>

#include "algorithms/common/angles.hpp"
#include "algorithms/localization/patch_features.hpp"

namespace tactus::localization {
namespace {

// Image whose pressure is a linear function of the hand-plane position at every cell centre.
TactileImage ramp(const std::shared_ptr<const SensorLayout>& layout, double base, double gx, double gy) {
  TactileImage img(layout);
  for (int p = 0; p < layout->pad_count(); ++p) {
    const auto& pl = layout->pads[p];
    for (int i = 0; i < pl.cells(); ++i) {
      img.pressure_kpa[layout->pad_offset(p) + i] = base + gx * pl.cell_centers_m(0, i) + gy * pl.cell_centers_m(1, i);
    }
  }
  return img;
}

TEST(PatchFeatures, ObservationsAreCellsStrictlyAboveTheThresholdPadByPad) {
  const auto layout = SensorLayout::thesis_default();
  TactileImage img(layout);
  img.at(0, 2, 3) = 5.0;
  img.at(0, 1, 1) = 2.0;  // equal to the threshold: not observed
  img.at(1, 0, 7) = 2.5;
  const auto obs = extract_observations(img, FeatureParams{2.0});
  ASSERT_EQ(obs.size(), 2u);
  EXPECT_EQ(obs[0].pad, 0);
  EXPECT_EQ(obs[0].row, 2);
  EXPECT_EQ(obs[0].col, 3);
  // Cell centres of the thesis layout: pad 0 centred at x = -5 mm, 20 mm pitch.
  EXPECT_NEAR(obs[0].position_m.x(), -0.005 + (3 - 3.5) * 0.02, 1e-15);
  EXPECT_NEAR(obs[0].position_m.y(), (2 - 3.5) * 0.02, 1e-15);
  EXPECT_EQ(obs[1].pad, 1);
  EXPECT_NEAR(obs[1].position_m.x(), 0.005 + 3.5 * 0.02, 1e-15);
  EXPECT_NEAR(obs[1].position_m.y(), -3.5 * 0.02, 1e-15);
}

TEST(PatchFeatures, TheTwoPadsAreHalfACellApart) {
  const auto layout = SensorLayout::thesis_default();
  TactileImage img(layout);
  img.at(0, 4, 4) = 10.0;
  img.at(1, 4, 4) = 10.0;
  const auto obs = extract_observations(img, FeatureParams{});
  ASSERT_EQ(obs.size(), 2u);
  EXPECT_NEAR(obs[1].position_m.x() - obs[0].position_m.x(), 0.010, 1e-15);
  EXPECT_NEAR(obs[1].position_m.y() - obs[0].position_m.y(), 0.0, 1e-15);
}

TEST(PatchFeatures, PatchRepeatsTheBorderCells) {
  const auto layout = SensorLayout::thesis_default();
  TactileImage img(layout);
  for (int r = 0; r < 8; ++r) {
    for (int c = 0; c < 8; ++c) img.at(0, r, c) = 10.0 * r + c;
  }
  const Appearance a = patch_around(img, 0, 0, 0);
  // Rows -1, 0, 1 -> 0, 0, 1; columns likewise.
  const double expected[9] = {0, 0, 1, 0, 0, 1, 10, 10, 11};
  for (int i = 0; i < 9; ++i) EXPECT_EQ(a[i], expected[i]) << i;
  const Appearance b = patch_around(img, 0, 7, 4);
  const double expected_b[9] = {63, 64, 65, 73, 74, 75, 73, 74, 75};
  for (int i = 0; i < 9; ++i) EXPECT_EQ(b[i], expected_b[i]) << i;
}

TEST(PatchFeatures, GradientOfALinearRampIsExact) {
  // Sobel differentiates a linear function exactly, so every interior cell sees the ramp's
  // gradient: direction atan2(gy, gx), magnitude in kPa per metre.
  const auto layout = SensorLayout::thesis_default();
  const double gx = -300.0, gy = 400.0;  // kPa/m
  const auto obs = extract_observations(ramp(layout, 100.0, gx, gy), FeatureParams{0.0});
  int interior = 0;
  for (const auto& o : obs) {
    if (o.row == 0 || o.row == 7 || o.col == 0 || o.col == 7) continue;
    ++interior;
    EXPECT_NEAR(o.gradient_kpa_per_m, 500.0, 1e-9);
    EXPECT_NEAR(angle_diff(o.theta, std::atan2(gy, gx)), 0.0, 1e-12);
  }
  EXPECT_EQ(interior, 2 * 36);
}

TEST(PatchFeatures, GradientUsesTheCalibratedPitch) {
  // Unequal pitches (the thesis's first sensor: 2.12 cm in x, 2.00 cm in y) still give the true
  // hand-plane gradient.
  auto layout = std::make_shared<SensorLayout>();
  layout->pads.push_back(PadLayout::grid(8, 8, 0.0212, 0.0200, 0.0, 0.0));
  const double gx = 250.0, gy = 100.0;
  const auto obs = extract_observations(ramp(layout, 100.0, gx, gy), FeatureParams{0.0});
  const Observation& o = obs[3 * 8 + 4];
  ASSERT_EQ(o.row, 3);
  ASSERT_EQ(o.col, 4);
  EXPECT_NEAR(o.gradient_kpa_per_m, std::hypot(gx, gy), 1e-9);
  EXPECT_NEAR(o.theta, std::atan2(gy, gx), 1e-12);
}

TEST(PatchFeatures, FlatPatchHasAngleZero) {
  const auto layout = SensorLayout::thesis_default();
  TactileImage img(layout);
  img.pressure_kpa.setConstant(7.0);
  for (const auto& o : extract_observations(img, FeatureParams{})) {
    EXPECT_EQ(o.theta, 0.0);
    EXPECT_EQ(o.gradient_kpa_per_m, 0.0);
  }
}

}  // namespace
}  // namespace tactus::localization
