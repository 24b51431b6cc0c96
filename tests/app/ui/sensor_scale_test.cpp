// The heat maps' automatic colour scale (docs/sensors.md): a normal 15 N grip fills most of it on
// the thesis's sensor and on a 16 x 16 one, where the old fixed 20 kPa scale left it nearly black.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "app/sim_session.hpp"
#include "app/tactile_monitor.hpp"

namespace tactus::app {
namespace {

TEST(SensorScale, RoundsUpToOneTwoTwoAndAHalfOrFive) {
  EXPECT_DOUBLE_EQ(nice_scale_top(3.2), 5.0);
  EXPECT_DOUBLE_EQ(nice_scale_top(6.1), 10.0);
  EXPECT_DOUBLE_EQ(nice_scale_top(0.9), 1.0);
  EXPECT_DOUBLE_EQ(nice_scale_top(20.0), 20.0);
  EXPECT_DOUBLE_EQ(nice_scale_top(21.0), 25.0);
  EXPECT_DOUBLE_EQ(nice_scale_top(2.2), 2.5);
}

void expect_grip_fills_the_scale(const std::string& scene) {
  SimSession session(scene, 0, {}, [] { return 0.0; });
  TactileMonitor monitor(session);
  session.step(1500);  // the jaws close on the held tool and it settles
  monitor.update();
  const auto* f = monitor.latest();
  ASSERT_NE(f, nullptr);
  const double peak = f->pressure.pressure_kpa.maxCoeff();
  const double top = monitor.auto_scale_kpa();
  ASSERT_GT(peak, 1.8) << scene;
  EXPECT_LE(peak, top) << scene;
  EXPECT_GE(peak, 0.4 * top) << scene << ": the brightest cell is at least 40 % of the scale";
  EXPECT_LT(top, 20.0) << scene;
}

TEST(SensorScale, ANormalGripFillsTheDefaultScale) { expect_grip_fills_the_scale("grasp"); }

TEST(SensorScale, ANormalGripFillsTheScaleOfA16x16Sensor) {
  const auto dir = std::filesystem::temp_directory_path() / ("tactus_sensor_scale_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "fine-grasp.toml") << "[table]\nheight_m = 0.75\n[gripper]\nposition_m = [0, 0, 1.05]\n"
                                            "[tactile]\nsensor = \"fine-16x16\"\n"
                                            "[[object]]\nname = \"screwdriver\"\nin_hand = [5, 0, 0]\n";
  expect_grip_fills_the_scale((dir / "fine-grasp.toml").string());
  std::filesystem::remove_all(dir);
}

TEST(SensorScale, TaxelListCellsTakeTheClosestPairsSpacing) {
  PadLayout pad;
  pad.rows = 1;
  pad.cols = 3;
  pad.cell_centers_m.resize(2, 3);
  pad.cell_centers_m << 0.0, 0.012, 0.030, 0.0, 0.0, 0.01;
  EXPECT_NEAR(cell_size_m(pad).x(), 0.012, 1e-12);
  EXPECT_NEAR(cell_size_m(pad).y(), 0.012, 1e-12);
}

}  // namespace
}  // namespace tactus::app
