// tactus-headless with sensors from files: `sensor synth-log` + `sensor fit` recover a known
// sensor; malformed sensor files and logs exit 2 naming what is wrong; a 16 x 16 sensor runs
// through grasps, localization and PCA.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "../tactile_analysis/run_cli.hpp"
#include "algorithms/common/rng.hpp"
#include "engine/io/tactile_csv.hpp"
#include "engine/scene/scene_spec.hpp"
#include "engine/sensors/sensor_file.hpp"
#include "engine/tasks/grasp.hpp"

namespace tactus {
namespace {

using ::testing::HasSubstr;
using test_cli::Scratch;
using Json = nlohmann::json;

// thesis-8x8 with other foam and law, and per-taxel gains in 0.85 .. 1.15 (mean 1) and offsets 2 .. 8 counts.
sensors::SensorFile known_sensor() {
  auto s = sensors::load_sensor("thesis-8x8");
  s.name = "known";
  s.params.foam_stiffness_kpa_per_mm = 15.0;
  s.params.spread_m = 0.004;
  s.params.electronics.a = 25000.0;
  s.params.electronics.b = 0.9;
  s.params.electronics.c_kpa = 0.3;
  s.params.electronics.noise_counts = 1.0;
  Rng rng(42);
  std::vector<double> g(64), o(64);
  double mean = 0;
  for (int k = 0; k < 64; ++k) {
    g[static_cast<std::size_t>(k)] = rng.uniform(0.85, 1.15);
    o[static_cast<std::size_t>(k)] = rng.uniform(2.0, 8.0);
    mean += g[static_cast<std::size_t>(k)] / 64.0;
  }
  for (auto& v : g) v /= mean;
  for (auto& pad : s.params.pads) {
    pad.taxel_gain = g;
    pad.taxel_offset_counts = o;
  }
  return s;
}

TEST(SensorCli, FitOfASynthesisedLogRecoversTheKnownSensor) {
  Scratch dir;
  const auto truth = known_sensor();
  dir.write("known.toml", sensors::format_sensor_file(truth));
  auto r = dir.run("sensor synth-log --sensor known.toml --presses 192 --seed 1 --out presses.csv --json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(Json::parse(r.out)["presses"], 192);
  EXPECT_THAT(dir.read("presses.csv"), HasSubstr("press,indenter,radius_mm,x_mm,y_mm,depth_mm,force_n,c0,"));
  r = dir.run("sensor fit --log presses.csv --sensor thesis-8x8 --out fitted.toml --report rep --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const Json j = Json::parse(r.out);
  EXPECT_LT(j["rms_after_counts"].get<double>(), 0.3 * j["rms_before_counts"].get<double>());
  EXPECT_EQ(j["undetermined"].size(), 0u) << j["undetermined"].dump();
  const auto fitted = sensors::load_sensor_file(dir.path("fitted.toml"));
  // Tolerances (docs/sensors.md): stiffness, spread 3 %; a 10 %; b 0.03; c 0.3 kPa; gains 0.03;
  // offsets 1.5 counts; noise 0.25 counts.
  EXPECT_NEAR(fitted.params.foam_stiffness_kpa_per_mm, 15.0, 0.03 * 15.0);
  EXPECT_NEAR(fitted.params.spread_m, 0.004, 0.03 * 0.004);
  EXPECT_NEAR(fitted.params.electronics.a, 25000.0, 0.10 * 25000.0);
  EXPECT_NEAR(fitted.params.electronics.b, 0.9, 0.03);
  EXPECT_NEAR(fitted.params.electronics.c_kpa, 0.3, 0.3);
  EXPECT_NEAR(fitted.params.electronics.noise_counts, 1.0, 0.25);
  double worst_gain = 0, worst_offset = 0;
  for (int k = 0; k < 64; ++k) {
    worst_gain = std::max(worst_gain, std::abs(fitted.pad().taxel_gain[k] - truth.pad().taxel_gain[k]));
    worst_offset = std::max(worst_offset, std::abs(fitted.pad().taxel_offset_counts[k] - truth.pad().taxel_offset_counts[k]));
  }
  EXPECT_LT(worst_gain, 0.03);
  EXPECT_LT(worst_offset, 1.5);
  for (const char* f : {"rep/report.json", "rep/residuals.csv", "rep/gain_map.png", "rep/offset_map.png"}) {
    EXPECT_TRUE(dir.exists(f)) << f;
  }
  EXPECT_EQ(dir.read("rep/gain_map.png").substr(1, 3), "PNG");
  // The fitted file is a sensor a scene can use.
  const auto again = dir.run("sensor synth-log --sensor fitted.toml --presses 2 --out again.csv");
  EXPECT_EQ(again.status, 0) << again.err;
}

TEST(SensorCli, SameSeedSameLog) {
  Scratch dir;
  ASSERT_EQ(dir.run("sensor synth-log --sensor fine-16x16 --protocol mixed --presses 20 --seed 4 --out a.csv").status, 0);
  ASSERT_EQ(dir.run("sensor synth-log --sensor fine-16x16 --protocol mixed --presses 20 --seed 4 --out b.csv").status, 0);
  EXPECT_EQ(dir.read("a.csv"), dir.read("b.csv"));
}

TEST(SensorCli, MalformedLogsExitTwoNamingWhatIsWrong) {
  Scratch dir;
  ASSERT_EQ(dir.run("sensor synth-log --sensor triaxial-4x4 --presses 3 --out good.csv").status, 0);
  const std::string good = dir.read("good.csv");
  const std::string header = good.substr(good.find("press,"), good.find('\n', good.find("press,")) - good.find("press,") + 1);
  std::string counts;
  for (int k = 0; k < 16; ++k) counts += ",0";
  struct Case {
    std::string text, expect;
  };
  const Case cases[] = {
      {"press,indenter,radius_mm,x_mm,y_mm,depth_mm,force_n,c0,c1\n", "2 count columns, the sensor has 16 taxels"},
      {"press,shape,radius_mm\n", "expected 'indenter'"},
      {header + "0,cube,10,0,0,1," + "5" + counts + "\n", "column 'indenter': 'cube'"},
      {header + "0,ball,10,0,0,1,five" + counts + "\n", "column 'force_n': 'five' is not a number"},
      {header + "0,ball,10,0,0,1,5" + counts.substr(0, counts.size() - 1) + "1.5\n", "column 'c15': 1.5 is not a whole count"},
      {header + "0,ball,10,0,0,1,5,0\n", "fields, the header has 23"},
      {header, "no presses"},
  };
  for (const auto& c : cases) {
    dir.write("bad.csv", c.text);
    const auto r = dir.run("sensor fit --log bad.csv --sensor triaxial-4x4 --out fitted.toml");
    EXPECT_EQ(r.status, 2) << c.text;
    EXPECT_THAT(r.err, HasSubstr("bad.csv")) << c.text;
    EXPECT_THAT(r.err, HasSubstr(c.expect)) << c.text;
    EXPECT_FALSE(dir.exists("fitted.toml"));
  }
  auto r = dir.run("sensor fit --log good.csv --sensor fine-16x16 --out fitted.toml");  // 16 counts, 256 taxels
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr("the sensor has 256 taxels"));
  r = dir.run("sensor synth-log --sensor triaxial-4x4 --force-range 5,1 --out x.csv");
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr("--force-range"));
  EXPECT_FALSE(dir.exists("x.csv"));
}

TEST(SensorCli, MalformedSensorFilesExitTwoNamingTheField) {
  Scratch dir;
  dir.write("bad.toml", "name = \"bad\"\n[readout]\nkind = \"piezo\"\nlaw_b = -1\n");
  auto r = dir.run("sensor synth-log --sensor bad.toml --out x.csv");
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr("bad.toml"));
  EXPECT_THAT(r.err, HasSubstr("readout.law_b"));
  EXPECT_FALSE(dir.exists("x.csv"));
  r = dir.run("sensor synth-log --sensor nothing-like-it --out x.csv");
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr("thesis-8x8"));
  // A scene naming a malformed sensor fails where the scene is read.
  dir.write("scene.toml", "[tactile]\nsensor = \"bad.toml\"\n");
  r = dir.run("grasps --object screwdriver --count 1 --scene scene.toml --out d.jsonl");
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr("readout.law_b"));
  EXPECT_FALSE(dir.exists("d.jsonl"));
}

TEST(SensorCli, A16x16SensorRunsThroughGraspsLocalizationAndPca) {
  Scratch dir;
  dir.write("fine.toml",
            "name = \"fine\"\n[table]\nheight_m = 0.75\n[gripper]\nposition_m = [0, 0, 1.05]\n[tactile]\nsensor = \"fine-16x16\"\n"
            "[[object]]\nname = \"screwdriver\"\nin_hand = [5, 0, 0]\n");
  auto r = dir.run("grasps --object screwdriver --count 16 --scene fine.toml --seed 2 --out data.jsonl --json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(dir.read("data.jsonl"), HasSubstr("\"rows\":16"));
  r = dir.run("localize --data data.jsonl --method voting --cv loo --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const Json loc = Json::parse(r.out);
  EXPECT_EQ(loc["failed"], 0);
  // Better than placing every grasp at the mean pose (the handle positions spread over +-2 cm
  // along and across, angles over the object's range).
  EXPECT_LT(loc["mean_position_error_cm"].get<double>(), 3.0);

  // PCA of 16 x 16 frames: grasps at several angles, frames through the CSV format.
  const auto scene = scene::load_scene_file(dir.path("fine.toml"));
  std::vector<TactileImage> images;
  std::vector<double> times;
  for (int i = 0; i < 6; ++i) {
    tasks::GraspRequest req;
    req.object = scene::load_object("screwdriver");
    const double a = -40.0 + 16.0 * i;
    req.pose = {5.0 * std::cos(a * M_PI / 180.0), 5.0 * std::sin(a * M_PI / 180.0), a};
    images.push_back(tasks::perform_grasp(scene, req, 10 + i).frame.pressure);
    times.push_back(0.02 * i);
  }
  dir.write("frames.csv", io::format_tactile_csv(TactileSeries::from_images(images, times)));
  r = dir.run("pca --frames frames.csv --components 2 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const Json pca = Json::parse(r.out);
  EXPECT_EQ(pca["cells"], 512);
  EXPECT_GT(pca["explained_variance_ratio"][0].get<double>(), 0.2);
}

}  // namespace
}  // namespace tactus
