// The tactile sensing model checked against physics: footprints follow the geometry, pressure
// integrates to the solver's force, more force gives more signal, calibration finds the pitch.
#include <gtest/gtest.h>

#include <cmath>

#include "algorithms/common/angles.hpp"
#include "engine/scene/scene_spec.hpp"
#include "engine/sensors/tactile_sensor.hpp"
#include "engine/tasks/calibration.hpp"
#include "engine/tasks/grasp.hpp"

namespace tactus {
namespace {

// The screwdriver's handle centre (5 cm behind its frame origin) put at hand-plane (cx, cy).
tasks::GraspSession grip_screwdriver(double angle_deg, double cx_cm, double cy_cm, double force_n,
                                     const scene::SceneSpec& base = scene::load_scene("grasp"), std::uint64_t seed = 0) {
  tasks::GraspRequest req;
  req.object = scene::load_object("screwdriver");
  const double a = deg_to_rad(angle_deg);
  req.pose = {cx_cm + 5.0 * std::cos(a), cy_cm + 5.0 * std::sin(a), angle_deg};
  req.grip_force_n = force_n;
  return tasks::perform_grasp(base, req, seed);
}

struct Footprint {
  double angle_rad = 0;   // principal axis, mod pi
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  int active = 0;
  double sum_kpa = 0;
};

// Pressure-weighted principal axis and centroid of both pads' active cells (hand plane).
Footprint footprint(const TactileImage& img) {
  Footprint f;
  double w = 0;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (int p = 0; p < img.layout->pad_count(); ++p) {
    const auto& pad = img.layout->pads[p];
    for (int k = 0; k < pad.cells(); ++k) {
      const double v = img.pressure_kpa[img.layout->pad_offset(p) + k];
      if (v <= 0) continue;
      ++f.active;
      f.sum_kpa += v;
      w += v;
      mean += v * pad.cell_centers_m.col(k);
    }
  }
  if (w <= 0) return f;
  mean /= w;
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (int p = 0; p < img.layout->pad_count(); ++p) {
    const auto& pad = img.layout->pads[p];
    for (int k = 0; k < pad.cells(); ++k) {
      const double v = img.pressure_kpa[img.layout->pad_offset(p) + k];
      if (v <= 0) continue;
      const Eigen::Vector2d d = pad.cell_centers_m.col(k) - mean;
      cov += v * d * d.transpose();
    }
  }
  f.angle_rad = 0.5 * std::atan2(2 * cov(0, 1), cov(0, 0) - cov(1, 1));
  f.centroid = mean;
  return f;
}

class HandleBand : public ::testing::TestWithParam<double> {};

TEST_P(HandleBand, FollowsTheHandleAxisAndLine) {
  const double angle = GetParam();
  auto s = grip_screwdriver(angle, 0.5, -1.0, 15.0);
  const Footprint f = footprint(s.frame.pressure);
  ASSERT_GE(f.active, 6);
  const double true_axis = deg_to_rad(s.outcome.true_pose.angle_deg);
  double err = std::abs(angle_diff(f.angle_rad, true_axis));
  err = std::min(err, kPi - err);  // an axis, not a direction
  EXPECT_LT(rad_to_deg(err), 10.0) << "band axis " << rad_to_deg(f.angle_rad) << " vs handle " << s.outcome.true_pose.angle_deg;
  // Distance of the centroid from the handle's line through the object origin.
  const Eigen::Vector2d origin(0.01 * s.outcome.true_pose.x_cm, 0.01 * s.outcome.true_pose.y_cm);
  const Eigen::Vector2d dir(std::cos(true_axis), std::sin(true_axis));
  const Eigen::Vector2d d = f.centroid - origin;
  EXPECT_LT(std::abs(dir.x() * d.y() - dir.y() * d.x()), 0.01);
}

INSTANTIATE_TEST_SUITE_P(Angles, HandleBand, ::testing::Values(0.0, 30.0, 60.0, 90.0, 135.0, -20.0));

TEST(TactileSensor, MoreGripForceGivesMoreSignalUpToSaturation) {
  double last_sum = 0;
  int last_active = 0;
  for (double force : {4.0, 8.0, 16.0, 32.0, 64.0}) {
    auto s = grip_screwdriver(20.0, 0.0, 0.0, force);
    const Footprint f = footprint(s.frame.pressure);
    EXPECT_GT(f.sum_kpa, last_sum) << force << " N";
    EXPECT_GE(f.active, last_active) << force << " N";
    last_sum = f.sum_kpa;
    last_active = f.active;
    EXPECT_LE(s.frame.pressure.pressure_kpa.maxCoeff(), 100.0);
  }
}

TEST(TactileSensor, SummedPressureTimesAreaEqualsTheNormalForce) {
  auto s = grip_screwdriver(10.0, 0.0, 0.0, 15.0);
  Eigen::VectorXd ideal;
  std::array<double, 2> force{};
  s.sensor->ideal_now(ideal, force);
  const double cell_area = 0.02 * 0.02;
  for (int p = 0; p < 2; ++p) {
    const double integral_n = ideal.segment(64 * p, 64).sum() * 1000.0 * cell_area;
    EXPECT_NEAR(integral_n, force[p], 0.03 * force[p]) << "pad " << p;
    // The closing axis is horizontal: each pad carries the grip force.
    EXPECT_NEAR(force[p], 15.0, 0.05 * 15.0) << "pad " << p;
  }
}

TEST(TactileSensor, ABallLightsACompactBlob) {
  tasks::GraspRequest req;
  req.object = scene::load_object("probe");
  req.pose = {1.0, 1.0, 0.0};
  req.grip_force_n = 10.0;
  auto s = tasks::perform_grasp(req, 0);
  for (int p = 0; p < 2; ++p) {
    const auto pad = s.frame.pressure.pad(p);
    Eigen::Index br = 0, bc = 0;
    ASSERT_GT(pad.maxCoeff(&br, &bc), 0.0);
    int active = 0;
    for (int r = 0; r < 8; ++r) {
      for (int c = 0; c < 8; ++c) {
        if (pad(r, c) <= 0) continue;
        ++active;
        EXPECT_LE(std::abs(r - br), 1);
        EXPECT_LE(std::abs(c - bc), 1);
      }
    }
    EXPECT_LE(active, 4) << "pad " << p;
  }
}

TEST(TactileSensor, PadsTouchingEachOtherRegisterOnBoth) {
  // Jaws closed on nothing: the foams press face to face over the pads' overlap.
  scene::SceneSpec spec = scene::load_scene("grasp");
  spec.objects.clear();
  spec.gripper.closed = true;
  spec.gripper.opening_m = 0.01;
  world::World w(spec, 0);
  sensors::TactileSensor sensor(w, spec.tactile);
  w.step_seconds(0.5);
  EXPECT_LT(w.gripper().opening_m(), 0.0);  // the foams are compressed into each other
  Eigen::VectorXd ideal;
  std::array<double, 2> force{};
  sensor.ideal_now(ideal, force);
  for (int p = 0; p < 2; ++p) {
    int loaded = 0;
    for (int k = 0; k < 64; ++k) loaded += ideal[64 * p + k] > 0 ? 1 : 0;
    // Half a cell of pad 0 hangs past pad 1 (and the other way round): 56 cells overlap fully.
    EXPECT_GE(loaded, 56) << "pad " << p;
    EXPECT_NEAR(force[p], spec.gripper.grip_force_n, 0.05 * spec.gripper.grip_force_n) << "pad " << p;
    EXPECT_NEAR(ideal.segment(64 * p, 64).sum() * 1000.0 * 0.0004, force[p], 0.05 * force[p]) << "pad " << p;
  }
}

TEST(TactileSensor, SameSeedSameFramesOtherSeedOtherNoise) {
  auto a = grip_screwdriver(30.0, 0.0, 0.0, 15.0, scene::load_scene("grasp"), 5);
  auto b = grip_screwdriver(30.0, 0.0, 0.0, 15.0, scene::load_scene("grasp"), 5);
  auto c = grip_screwdriver(30.0, 0.0, 0.0, 15.0, scene::load_scene("grasp"), 6);
  EXPECT_EQ(a.frame.adc, b.frame.adc);
  EXPECT_EQ(a.frame.pressure.pressure_kpa, b.frame.pressure.pressure_kpa);
  EXPECT_NE(a.frame.adc, c.frame.adc);
}

TEST(TactileSensor, DenserPadsWorkUnchanged) {
  scene::SceneSpec base = scene::parse_scene(
      "[table]\nheight_m = 0.75\n[gripper]\nposition_m = [0, 0, 1.05]\n[tactile]\nrows = 16\ncols = 16\npitch_mm = [10, 10]\n"
      "[[object]]\nname = \"screwdriver\"\nin_hand = [5, 0, 0]\n",
      "dense.toml");
  auto s = grip_screwdriver(45.0, 0.0, 0.0, 15.0, base);
  ASSERT_EQ(s.frame.pressure.layout->pads[0].rows, 16);
  const Footprint f = footprint(s.frame.pressure);
  EXPECT_GE(f.active, 20);
  double err = std::abs(angle_diff(f.angle_rad, deg_to_rad(s.outcome.true_pose.angle_deg)));
  EXPECT_LT(rad_to_deg(std::min(err, kPi - err)), 10.0);
}

TEST(Calibration, RecoversTheConfiguredPitchOfBothPads) {
  scene::SceneSpec spec = scene::load_scene("calibration");
  spec.tactile.pads[0].pitch_x_m = 0.0212;
  spec.tactile.pads[0].pitch_y_m = 0.0200;
  spec.tactile.pads[1].pitch_x_m = 0.0189;
  spec.tactile.pads[1].pitch_y_m = 0.0191;
  const auto cal = tasks::calibrate_pads(spec, {}, 3);
  for (int p = 0; p < 2; ++p) {
    EXPECT_EQ(cal[p].presses, 64);
    EXPECT_NEAR(cal[p].m1_m, spec.tactile.pads[p].pitch_x_m, 0.0005) << "pad " << p;
    EXPECT_NEAR(cal[p].m2_m, spec.tactile.pads[p].pitch_y_m, 0.0005) << "pad " << p;
  }
  // Column 0 of pad 1 lies half a cell (10 mm shift) further along x than pad 0's, less the
  // difference of the two grids' half-widths.
  const double expect_b1_0 = -0.005 - 3.5 * 0.0212;
  const double expect_b1_1 = 0.005 - 3.5 * 0.0189;
  EXPECT_NEAR(cal[0].b1_m, expect_b1_0, 0.002);
  EXPECT_NEAR(cal[1].b1_m, expect_b1_1, 0.002);
}

}  // namespace
}  // namespace tactus
