// Frames of any layout, with shear channels, through the files: recordings, frame JSON and the
// tactile CSV keep a 16 x 16 or taxel-list layout and the shear values.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "algorithms/common/error.hpp"
#include "engine/io/frame_json.hpp"
#include "engine/io/recording.hpp"
#include "engine/io/tactile_csv.hpp"
#include "engine/scene/scene_spec.hpp"
#include "engine/sensors/sensor_file.hpp"
#include "engine/tasks/grasp.hpp"

namespace tactus {
namespace {

using ::testing::HasSubstr;

tasks::GraspSession triaxial_grip() {
  scene::SceneSpec base = scene::load_scene("grasp");
  sensors::apply_sensor(sensors::load_sensor("triaxial-4x4"), base.tactile);
  tasks::GraspRequest req;
  req.object = scene::load_object("screwdriver");
  req.pose = {5.0, 0.0, 0.0};
  return tasks::perform_grasp(base, req, 1);
}

TEST(SensorIo, RecordingsKeepTheShearChannels) {
  auto s = triaxial_grip();
  const auto& f = s.sensor->read_now();
  ASSERT_GT(f.shear_n.cwiseAbs().maxCoeff(), 0.0);
  const auto path = std::filesystem::temp_directory_path() / ("tactus_sensor_io_" + std::to_string(::getpid()) + ".jsonl");
  io::RecordingHeader h;
  h.task = "free";
  h.scene = "grasp";
  h.layout = s.sensor->layout();
  {
    io::RecordingWriter w(path, h);
    io::RecordedFrame rf;
    rf.sensors = f;
    w.append(rf);
    w.close();
  }
  const auto rec = io::read_recording(path);
  std::filesystem::remove(path);
  ASSERT_EQ(rec.frames.size(), 1u);
  const auto& back = rec.frames[0].sensors;
  ASSERT_EQ(back.shear_n.cols(), 32);
  EXPECT_LT((back.shear_n - f.shear_n).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((back.friction_force_n[1] - f.friction_force_n[1]).norm(), 1e-12);
  EXPECT_EQ(rec.header.layout->pads[0].rows, 4);
  // The frame JSON has them per pad too.
  const auto j = io::frame_to_json(f);
  ASSERT_TRUE(j["pads"][0].contains("shear_n"));
  EXPECT_EQ(j["pads"][0]["shear_n"].size(), 4u);
  EXPECT_DOUBLE_EQ(j["pads"][1]["friction_force_n"][1].get<double>(), f.friction_force_n[1].y());
}

TEST(SensorIo, TactileCsvKeepsALayoutItsHeaderCannotImply) {
  // Two 16 x 16 pads of 10 mm: not the CSV's default geometry (20 mm cells), so the centres go
  // into comment lines and come back.
  auto layout = SensorLayout::two_pads(16, 16, 0.010, 0.005, 0.0);
  Eigen::MatrixXd frames = Eigen::MatrixXd::Zero(512, 2);
  frames(17, 1) = 3.5;
  const TactileSeries series(layout, Eigen::Vector2d(0.0, 0.02), frames);
  const std::string text = io::format_tactile_csv(series);
  EXPECT_THAT(text, HasSubstr("# cell_centers_cm p0:"));
  const auto back = io::parse_tactile_csv(text, "fine.csv");
  for (int p = 0; p < 2; ++p) {
    EXPECT_LT((back.series.layout->pads[p].cell_centers_m - layout->pads[p].cell_centers_m).cwiseAbs().maxCoeff(), 1e-15);
  }
  EXPECT_EQ(back.series.frames(17, 1), 3.5);
  // The thesis's layout writes no comment line: its files are as before.
  const TactileSeries thesis(SensorLayout::thesis_default(), Eigen::VectorXd::Zero(1), Eigen::MatrixXd::Zero(128, 1));
  EXPECT_EQ(io::format_tactile_csv(thesis).rfind("t,p0_r0_c0", 0), 0u);
  // A malformed geometry line names the line and what it expected.
  try {
    (void)io::parse_tactile_csv("# cell_centers_cm p0: 1 2 3\nt,p0_r0_c0,p0_r0_c1\n0,1,2\n", "bad.csv");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("bad.csv:1"));
    EXPECT_THAT(e.what(), HasSubstr("expected 4"));
  }
}

}  // namespace
}  // namespace tactus
