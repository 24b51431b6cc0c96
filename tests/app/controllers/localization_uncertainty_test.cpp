// The localization controller's uncertainty drawing data: each mode's position ellipse and angle
// spread, as the heat maps draw them (without a window).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <thread>

#include "algorithms/common/angles.hpp"
#include "app/localization_controller.hpp"
#include "app/sim_session.hpp"

namespace tactus::app {
namespace {

template <class Done>
void wait_until(Done done) {
  while (!done()) std::this_thread::sleep_for(std::chrono::milliseconds(20));
}

TEST(ModeEllipses, AxesAndOutlineFollowTheCovariance) {
  // Hand-computed: standard deviations 2 cm along a direction 30 degrees from hand x and 1 cm
  // across it, angle sd 5 degrees; at 2 sigmas the semi-axes are 4 and 2 cm.
  const double a = deg_to_rad(30.0);
  Eigen::Matrix2d r;
  r << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
  localization::PoseEstimate e;
  e.valid = true;
  localization::PoseMode m;
  m.pose = {0.01, -0.02, deg_to_rad(45.0)};
  m.weight = 0.7;
  m.covariance.setZero();
  m.covariance.topLeftCorner<2, 2>() = r * Eigen::Vector2d(4e-4, 1e-4).asDiagonal() * r.transpose();
  m.covariance(2, 2) = std::pow(deg_to_rad(5.0), 2);
  e.modes = {m, m, m};
  e.pose = m.pose;
  const auto els = mode_ellipses(e, 2, 2.0, 16);
  ASSERT_EQ(els.size(), 2u);
  const ModeEllipse& el = els.front();
  EXPECT_NEAR(el.semi_major_m, 0.04, 1e-12);
  EXPECT_NEAR(el.semi_minor_m, 0.02, 1e-12);
  EXPECT_NEAR(std::abs(std::cos(el.major_direction_rad - a)), 1.0, 1e-9);  // either sense of the axis
  EXPECT_NEAR(el.angle_spread_rad, deg_to_rad(10.0), 1e-12);
  EXPECT_DOUBLE_EQ(el.weight, 0.7);
  ASSERT_EQ(el.outline_m.size(), 16u);
  for (const auto& q : el.outline_m) {  // every outline point on the ellipse (along/4 cm)^2 + (across/2 cm)^2 = 1
    const Eigen::Vector2d d = r.transpose() * (q - el.center_m);
    EXPECT_NEAR(std::pow(d.x() / 0.04, 2) + std::pow(d.y() / 0.02, 2), 1.0, 1e-9);
  }
  e.valid = false;
  EXPECT_TRUE(mode_ellipses(e).empty());
}

TEST(LocalizationController, AGraspShowsTheEllipseAndAngleSpreadOfItsModes) {
  SimSession session("scrape", 0, {}, [] { return 0.0; });
  LocalizationController L(session);
  L.settings.object = "hammer";
  L.settings.method = localization::Method::kVoting;
  L.settings.training_grasps = 8;
  ASSERT_TRUE(L.fit());
  wait_until([&] {
    L.poll();
    return !L.fitting();
  });
  L.poll();
  ASSERT_TRUE(L.has_model()) << L.error();
  ASSERT_TRUE(L.grasp_at({12.0, 0.0, 0.0}));  // the middle of the hammer's handle (12 cm from its frame) at the pad centre
  wait_until([&] {
    L.poll();
    return !L.grasping();
  });
  L.poll();
  ASSERT_TRUE(L.shown().has_value()) << L.error();
  const auto& shown = *L.shown();
  ASSERT_TRUE(shown.estimate.has_value() && shown.estimate->valid);
  ASSERT_FALSE(shown.ellipses.empty());
  EXPECT_LE(shown.ellipses.size(), 2u);
  const ModeEllipse& best = shown.ellipses.front();
  EXPECT_NEAR(best.center_m.x(), shown.estimate->pose.x, 1e-12);
  EXPECT_NEAR(best.center_m.y(), shown.estimate->pose.y, 1e-12);
  EXPECT_GT(best.semi_minor_m, 0.0);  // the votes' spread plus the kernel: never a point
  EXPECT_GE(best.semi_major_m, best.semi_minor_m);
  EXPECT_GT(best.angle_spread_rad, 0.0);
  EXPECT_GT(best.weight, 0.0);
  EXPECT_LE(best.weight, 1.0);
  EXPECT_EQ(best.outline_m.size(), 32u);

  // The studio's model carries the calibrated spread, as `localize fit` stores it, and the ellipses
  // are those of the scaled covariance: the raw ones times the position factor, the angle spread
  // times the angle factor.
  const auto model = L.model(localization::Method::kVoting);
  ASSERT_TRUE(model->spread_scale.has_value());
  EXPECT_GT(model->spread_scale->folds, 0);
  EXPECT_GT(model->spread_scale->trials, 0);
  io::LocalizationModelFile raw_model = *model;
  raw_model.spread_scale.reset();
  const auto scaled = mode_ellipses(localize_frame(*model, shown.frame.pressure, 7));
  const auto raw = mode_ellipses(localize_frame(raw_model, shown.frame.pressure, 7));
  ASSERT_EQ(scaled.size(), raw.size());
  ASSERT_FALSE(raw.empty());
  EXPECT_NEAR(scaled.front().semi_major_m, raw.front().semi_major_m * model->spread_scale->position, 1e-12);
  EXPECT_NEAR(scaled.front().semi_minor_m, raw.front().semi_minor_m * model->spread_scale->position, 1e-12);
  EXPECT_NEAR(scaled.front().angle_spread_rad, raw.front().angle_spread_rad * model->spread_scale->angle, 1e-12);
}

}  // namespace
}  // namespace tactus::app
