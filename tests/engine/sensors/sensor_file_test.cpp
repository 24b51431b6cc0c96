// Sensors from files (docs/sensors.md): the presets, a scene choosing one, taxel lists, the
// force read-out, shear channels against the physics, and malformed files.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "algorithms/common/error.hpp"
#include "engine/scene/scene_spec.hpp"
#include "engine/sensors/sensor_file.hpp"
#include "engine/sensors/tactile_sensor.hpp"
#include "engine/tasks/grasp.hpp"

namespace tactus {
namespace {

using ::testing::HasSubstr;

const char* kGraspScene = "[table]\nheight_m = 0.75\n[gripper]\nposition_m = [0, 0, 1.05]\n";

scene::SceneSpec scene_with(const std::string& tactile) {
  return scene::parse_scene(std::string(kGraspScene) + tactile + "\n[[object]]\nname = \"screwdriver\"\nin_hand = [5, 0, 0]\n",
                            "sensor_scene.toml");
}

tasks::GraspSession grip(const scene::SceneSpec& base, double angle_deg = 30.0, std::uint64_t seed = 3) {
  tasks::GraspRequest req;
  req.object = scene::load_object("screwdriver");
  req.pose = {5.0 * std::cos(angle_deg * M_PI / 180.0), 5.0 * std::sin(angle_deg * M_PI / 180.0), angle_deg};
  req.grip_force_n = 15.0;
  return tasks::perform_grasp(base, req, seed);
}

TEST(SensorFile, Thesis8x8IsTheDefaultSensorExactly) {
  const auto s = sensors::load_sensor("thesis-8x8");
  const sensors::TactileSensorParams d{};
  // Every field the file sets, compared through the file form (shortest round-trip numbers) ...
  sensors::SensorFile from_defaults{"thesis-8x8", s.description, "", d};
  EXPECT_EQ(sensors::format_sensor_file(s), sensors::format_sensor_file(from_defaults));
  // ... and the numbers the simulation uses, bit for bit.
  EXPECT_EQ(s.params.electronics.a, d.electronics.a);
  EXPECT_EQ(s.params.electronics.b, d.electronics.b);
  EXPECT_EQ(s.params.pads[0].pitch_x_m, d.pads[0].pitch_x_m);
  EXPECT_EQ(s.params.spread_m, d.spread_m);
  EXPECT_EQ(s.params.rate_hz, d.rate_hz);
}

TEST(SensorFile, ASceneChoosingThesis8x8GivesTheSameFramesAsNoChoice) {
  const auto a = grip(scene_with(""));
  const auto b = grip(scene_with("[tactile]\nsensor = \"thesis-8x8\""));
  ASSERT_EQ(a.frame.pressure.pressure_kpa.size(), 128);
  EXPECT_TRUE(a.frame.pressure.pressure_kpa == b.frame.pressure.pressure_kpa);  // exactly
  EXPECT_TRUE(a.frame.adc == b.frame.adc);
  EXPECT_GT(a.frame.pressure.pressure_kpa.maxCoeff(), 0.0);
  EXPECT_EQ(b.frame.shear_n.cols(), 0);  // no shear channels on the thesis's matrix
}

TEST(SensorFile, PresetsParseAndRoundTrip) {
  for (const std::string name : {"thesis-8x8", "fine-16x16", "triaxial-4x4"}) {
    const auto s = sensors::load_sensor(name);
    const auto again = sensors::parse_sensor_file(sensors::format_sensor_file(s), name + " (written)");
    EXPECT_EQ(sensors::format_sensor_file(again), sensors::format_sensor_file(s)) << name;
  }
  EXPECT_EQ(sensors::load_sensor("fine-16x16").pad().taxels(), 256);
  const auto tri = sensors::load_sensor("triaxial-4x4");
  EXPECT_TRUE(tri.params.shear);
  EXPECT_EQ(tri.params.readout, sensors::ReadoutKind::kForce);
  EXPECT_THAT(sensors::sensor_names(), ::testing::IsSupersetOf({"thesis-8x8", "fine-16x16", "triaxial-4x4"}));
}

TEST(SensorFile, Fine16x16GripsTheHandleWithFourTimesTheCells) {
  const auto s = grip(scene_with("[tactile]\nsensor = \"fine-16x16\""));
  ASSERT_EQ(s.frame.pressure.layout->pads[0].rows, 16);
  ASSERT_EQ(s.frame.pressure.pressure_kpa.size(), 512);
  // Pressure times area still integrates to the solver's force on each pad (ideal pressures).
  Eigen::VectorXd ideal;
  std::array<double, 2> force{};
  s.sensor->ideal_now(ideal, force);
  for (int p = 0; p < 2; ++p) {
    EXPECT_NEAR(ideal.segment(256 * p, 256).sum() * 1000.0 * 0.01 * 0.01, force[p], 0.03 * force[p]) << "pad " << p;
  }
  int active = 0;
  for (Eigen::Index i = 0; i < s.frame.pressure.pressure_kpa.size(); ++i) active += s.frame.pressure.pressure_kpa[i] > 0 ? 1 : 0;
  EXPECT_GE(active, 20);
}

TEST(SensorFile, ATaxelListAtTheGridCentresReadsLikeTheGrid) {
  // The 8 x 8 grid written as 64 explicit centres: the same pressures (up to rounding).
  std::string xs, ys;
  for (int r = 0; r < 8; ++r) {
    for (int c = 0; c < 8; ++c) {
      xs += (xs.empty() ? "" : ", ") + std::to_string(-70 + 20 * c);
      ys += (ys.empty() ? "" : ", ") + std::to_string(-70 + 20 * r);
    }
  }
  const std::string list = "[layout]\ncount = 64\ncenters_x_mm = [" + xs + "]\ncenters_y_mm = [" + ys +
                           "]\ntaxel_size_mm = [20, 20]\n[readout]\nnoise_counts = 0\n";
  const auto sensor = sensors::parse_sensor_file(list, "list.toml");
  ASSERT_TRUE(sensor.pad().explicit_centers());
  auto grid = scene_with("[tactile]\nnoise_counts = 0");
  auto listed = grid;
  sensors::apply_sensor(sensor, listed.tactile);
  const auto a = grip(grid), b = grip(listed);
  ASSERT_EQ(b.frame.pressure.layout->pads[0].rows, 1);
  ASSERT_EQ(b.frame.pressure.layout->pads[0].cols, 64);
  Eigen::VectorXd ia, ib;
  std::array<double, 2> fa{}, fb{};
  a.sensor->ideal_now(ia, fa);
  b.sensor->ideal_now(ib, fb);
  ASSERT_GT(ia.maxCoeff(), 1.0);
  EXPECT_LT((ia - ib).cwiseAbs().maxCoeff(), 1e-9 * ia.maxCoeff());
  EXPECT_TRUE(a.frame.pressure.layout->pads[1].cell_centers_m.isApprox(b.frame.pressure.layout->pads[1].cell_centers_m));
}

TEST(SensorFile, ShearChannelsSumToTheFrictionForceThatCarriesTheWeight) {
  // The hand points down, so the object's weight (hand +y) hangs on the pads' friction.
  const auto s = grip(scene_with("[tactile]\nsensor = \"triaxial-4x4\""), 0.0);
  const auto& f = s.sensor->read_now();
  ASSERT_EQ(f.shear_n.cols(), 32);
  Eigen::Vector2d sum_channels = Eigen::Vector2d::Zero(), sum_truth = Eigen::Vector2d::Zero();
  for (int p = 0; p < 2; ++p) {
    const Eigen::Vector2d pad_sum = f.shear_n.middleCols(16 * p, 16).rowwise().sum();
    EXPECT_NEAR((pad_sum - f.friction_force_n[p]).norm(), 0.0, 1e-9) << "pad " << p;
    sum_channels += pad_sum;
    sum_truth += f.friction_force_n[p];
  }
  const double weight_n = scene::load_object("screwdriver").mass_kg() * 9.81;
  EXPECT_NEAR(sum_channels.y(), weight_n, 0.1 * weight_n);  // independent: statics of the held tool
  EXPECT_LT(std::abs(sum_channels.x()), 0.1 * weight_n);
  // Force read-out: counts = 100 counts/N * F + 20 (12 bits), so the sensed force is close to the solver's.
  double sensed = 0;
  for (Eigen::Index k = 0; k < f.adc.size(); ++k) sensed += (f.adc[k] - 20.0) / 100.0;
  EXPECT_NEAR(sensed, f.normal_force_n[0] + f.normal_force_n[1], 0.05 * (f.normal_force_n[0] + f.normal_force_n[1]));
}

TEST(SensorFile, PerPadSensorsMayDifferInLayoutOnly) {
  // A 16 x 16 layout with the thesis's read-out, as a file beside the scene (a relative path).
  const auto dir = std::filesystem::temp_directory_path() / ("tactus_sensor_pad_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "pad16.toml") << "name = \"pad16\"\n[layout]\nrows = 16\ncols = 16\npitch_mm = [10, 10]\n";
  const auto s = scene::parse_scene(std::string(kGraspScene) + "[tactile]\n[tactile.pad1]\nsensor = \"pad16.toml\"\n",
                                    (dir / "scene.toml").string());
  std::filesystem::remove_all(dir);
  EXPECT_EQ(s.tactile.pads[0].rows, 8);
  EXPECT_EQ(s.tactile.pads[1].rows, 16);
  EXPECT_EQ(s.tactile.pads[1].pitch_x_m, 0.01);
  try {
    (void)scene_with("[tactile]\n[tactile.pad1]\nsensor = \"fine-16x16\"");  // 12-bit ADC, other noise
    FAIL() << "a pad with another read-out chain was accepted";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("pads may differ in layout only"));
    EXPECT_THAT(e.what(), HasSubstr("tactile.pad1.sensor"));
  }
}

struct Malformed {
  const char* text;
  const char* expect;
};

TEST(SensorFile, MalformedFilesNameWhatIsWrong) {
  const Malformed cases[] = {
      {"[layout]\nrows = 0\n", "layout.rows"},
      {"[layuot]\nrows = 8\n", "layuot"},
      {"[readout]\nkind = \"magic\"\n", "\"piezo\", \"force\""},
      {"[readout]\ntaxel_gain = [1, 2]\n", "expected an array of 64 numbers"},
      {"[layout]\ncount = 2\ncenters_x_mm = [0, 10]\ncenters_y_mm = [0, 0]\ntaxel_size_mm = [10, 10]\n[readout]\ncrosstalk = 0.1\n",
       "crosstalk"},
      {"[layout]\ncount = 2\ncenters_x_mm = [0]\ncenters_y_mm = [0, 0]\ntaxel_size_mm = [10, 10]\n", "centers_x_mm"},
      {"[layout]\nrows = 4\ncount = 2\n", "not both"},
      {"[foam]\nspread_mm = -1\n", "foam.spread_mm"},
      {"[readout]\nthreshold_kpa = 200\n", "threshold_kpa"},
      {"name = \"x\"\n[shear]\nenabled = 3\n", "shear.enabled"},
  };
  for (const auto& c : cases) {
    try {
      (void)sensors::parse_sensor_file(c.text, "bad.toml");
      ADD_FAILURE() << "accepted: " << c.text;
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), HasSubstr("bad.toml")) << c.text;
      EXPECT_THAT(e.what(), HasSubstr(c.expect)) << c.text;
    }
  }
  try {
    (void)scene_with("[tactile]\nsensor = \"no-such-sensor\"");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("no-such-sensor"));
    EXPECT_THAT(e.what(), HasSubstr("fine-16x16"));  // the known names are listed
  }
}

}  // namespace
}  // namespace tactus
