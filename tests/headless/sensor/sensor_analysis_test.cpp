// The analysis commands on any layout and with shear (docs/sensors.md): `similarity`, `pca`,
// `phases` and `localize` on frames of the fine-16x16 and triaxial-4x4 presets, and
// `--channels pressure|shear|both`: a case where only the shear differs is separated with shear
// and not without.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>

#include "../tactile_analysis/run_cli.hpp"
#include "engine/io/csv.hpp"
#include "engine/io/grasp_dataset.hpp"
#include "engine/io/tactile_csv.hpp"
#include "engine/scene/scene_spec.hpp"
#include "engine/tasks/grasp.hpp"
#include "engine/tasks/tactile_features.hpp"

namespace tactus {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;
using test_cli::Scratch;
using Json = nlohmann::json;

// Six frames on two 4 x 4 pads (the CSV's default 20 mm layout): the same pressure in every
// frame, the central 2 x 2 cells of each pad pressed; their shear is +0.2 N along x in frames
// 0 .. 2 and -0.2 N in frames 3 .. 5 (an object pulled one way, then the other).
std::string shear_only_differs_csv() {
  const auto layout = io::default_layout({{4, 4}, {4, 4}});
  Eigen::MatrixXd pressure = Eigen::MatrixXd::Zero(32, 6);
  io::ShearSeries shear{Eigen::MatrixXd::Zero(32, 6), Eigen::MatrixXd::Zero(32, 6)};
  Eigen::VectorXd t(6);
  for (int f = 0; f < 6; ++f) {
    t[f] = 0.02 * f;
    for (int p = 0; p < 2; ++p) {
      for (int r = 1; r <= 2; ++r) {
        for (int c = 1; c <= 2; ++c) {
          const int k = 16 * p + 4 * r + c;
          pressure(k, f) = 5.0;
          shear.x_n(k, f) = f < 3 ? 0.2 : -0.2;
        }
      }
    }
  }
  return io::format_tactile_csv(TactileSeries(layout, t, pressure), &shear);
}

// Cosine-normalized similarity of frames i and j.
double normalized(const Eigen::MatrixXd& s, int i, int j) { return s(i, j) / std::sqrt(s(i, i) * s(j, j)); }

Eigen::MatrixXd matrix_of(const Scratch& dir, const std::string& name) {
  return io::read_csv(dir.path(name)).values;
}

TEST(SensorAnalysis, SimilaritySeparatesOppositeShearOnlyWithShearChannels) {
  Scratch dir;
  dir.write("f.csv", shear_only_differs_csv());
  auto r = dir.run("similarity --frames f.csv --out p.csv --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const Eigen::MatrixXd p = matrix_of(dir, "p.csv");
  EXPECT_EQ(p.maxCoeff(), p.minCoeff());  // the pressures alone cannot tell the frames apart
  EXPECT_FALSE(Json::parse(r.out).contains("channels"));  // the default prints what it printed before

  r = dir.run("similarity --frames f.csv --channels both --out b.csv --json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(Json::parse(r.out)["cells"], 96);  // pressure, shear x, shear y of 32 cells
  EXPECT_EQ(Json::parse(r.out)["channels"], "both");
  const Eigen::MatrixXd b = matrix_of(dir, "b.csv");
  // Same pull: as similar as a frame to itself; opposite pull: less. Hand-computed: 8 pressed
  // cells carry +-0.5 kPa of traction (0.2 N on 4 cm^2), so at gamma_c = 1 the 1 kPa apart pairs
  // weigh exp(-1) instead of 1.
  EXPECT_DOUBLE_EQ(b(0, 1), b(0, 0));
  EXPECT_DOUBLE_EQ(b(3, 5), b(3, 3));
  EXPECT_LT(b(0, 3), b(0, 0) - 1.0);
  EXPECT_DOUBLE_EQ(b(0, 3), b(2, 4));

  // Shear alone separates them as well.
  r = dir.run("similarity --frames f.csv --channels shear --out s.csv");
  ASSERT_EQ(r.status, 0) << r.err;
  const Eigen::MatrixXd s = matrix_of(dir, "s.csv");
  EXPECT_LT(s(0, 4), s(0, 1) - 1.0);
}

TEST(SensorAnalysis, PcaFindsTheShearDirectionOnlyWithShearChannels) {
  Scratch dir;
  dir.write("f.csv", shear_only_differs_csv());
  auto r = dir.run("pca --frames f.csv --components 1 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(Json::parse(r.out)["total_variance"].get<double>(), 0.0);  // equal pressures: nothing varies

  r = dir.run("pca --frames f.csv --components 1 --channels both --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const Json j = Json::parse(r.out);
  EXPECT_EQ(j["cells"], 96);
  EXPECT_NEAR(j["explained_variance_ratio"][0].get<double>(), 1.0, 1e-12);
  // The direction: the shear x of the 8 pressed cells, equal weights 1/sqrt(8); nothing else.
  const auto& c = j["components"][0];
  for (int k = 0; k < 96; ++k) {
    const int cell = k % 32, r_ = (cell % 16) / 4, c_ = cell % 4;
    const bool pressed_x = k >= 32 && k < 64 && r_ >= 1 && r_ <= 2 && c_ >= 1 && c_ <= 2;
    EXPECT_NEAR(c[k].get<double>(), pressed_x ? 1.0 / std::sqrt(8.0) : 0.0, 1e-12) << "feature " << k;
  }
}

TEST(SensorAnalysis, PhasesSplitOppositePullsWithShearChannels) {
  Scratch dir;
  dir.write("f.csv", shear_only_differs_csv());
  const auto r = dir.run("phases --frames f.csv --k 2 --channels both --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const Json j = Json::parse(r.out);
  EXPECT_EQ(j["series"][0]["phase_of_row"], Json::parse("[0,0,0,1,1,1]"));
  EXPECT_NE(j["series"][0]["clusters"][0], j["series"][0]["clusters"][3]);
}

TEST(SensorAnalysis, DtwSeparatesOppositePullsOnlyWithShearChannels) {
  // Series A: frames 0 .. 2 of the file (pull +x); series B: frames 3 .. 5 (pull -x).
  Scratch dir;
  const io::TactileCsv all = io::parse_tactile_csv(shear_only_differs_csv(), "f.csv");
  for (int s = 0; s < 2; ++s) {
    const TactileSeries part(all.series.layout, all.series.t_s.segment(3 * s, 3), all.series.frames.middleCols(3 * s, 3));
    const io::ShearSeries sh{all.shear->x_n.middleCols(3 * s, 3), all.shear->y_n.middleCols(3 * s, 3)};
    dir.write(s == 0 ? "a.csv" : "b.csv", io::format_tactile_csv(part, &sh));
  }
  auto r = dir.run("dtw --series a.csv --series b.csv --out p.csv --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const Json p = Json::parse(r.out)["similarity"];
  EXPECT_EQ(p[0][1].get<double>(), p[0][0].get<double>());  // equal pressures: no difference
  r = dir.run("dtw --series a.csv --series b.csv --channels both --out m_both.csv --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const Json b = Json::parse(r.out)["similarity"];
  EXPECT_LT(b[0][1].get<double>(), b[0][0].get<double>() - 1.0);
}

TEST(SensorAnalysis, ShearChannelsOfAFileWithoutShearAndBadChoicesExit2) {
  Scratch dir;
  const TactileSeries plain(io::default_layout({{2, 2}}), Eigen::VectorXd::LinSpaced(3, 0.0, 0.04),
                            Eigen::MatrixXd::Constant(4, 3, 1.0));
  dir.write("plain.csv", io::format_tactile_csv(plain));
  for (const char* cmd : {"similarity --frames plain.csv --out s.csv --channels shear",
                          "pca --frames plain.csv --components 1 --channels both",
                          "phases --frames plain.csv --k 1 --channels shear"}) {
    const auto r = dir.run(cmd);
    EXPECT_EQ(r.status, 2) << cmd;
    EXPECT_THAT(r.err, HasSubstr("plain.csv"));
    EXPECT_THAT(r.err, HasSubstr("needs shear columns"));
  }
  EXPECT_FALSE(dir.exists("s.csv"));
  const auto r = dir.run("pca --frames plain.csv --components 1 --channels normal");
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr("--channels"));
  EXPECT_THAT(r.err, HasSubstr("pressure"));
  EXPECT_THAT(r.err, HasSubstr("both"));
}

// The screwdriver held by the triaxial sensor with the hand pointing down (rpy 0) and up (rpy
// 180, 0, 0): the pads press the same (the grip carries the weight, not the jaws' normal force),
// while the friction that carries the weight points along hand +y in one and -y in the other.
TEST(SensorAnalysis, AToolHeldUpOrDownIsFurtherApartWithShear) {
  Scratch dir;
  std::vector<TactileImage> images;
  std::vector<double> times;
  io::ShearSeries sh{Eigen::MatrixXd(32, 4), Eigen::MatrixXd(32, 4)};
  for (int i = 0; i < 4; ++i) {
    const std::string rpy = i < 2 ? "0, 0, 0" : "180, 0, 0";
    const auto scene = scene::parse_scene("[table]\nheight_m = 0.75\n[gripper]\nposition_m = [0, 0, 1.05]\nrpy_deg = [" + rpy +
                                              "]\n[tactile]\nsensor = \"triaxial-4x4\"\n",
                                          "updown.toml");
    tasks::GraspRequest req;
    req.object = scene::load_object("screwdriver");
    req.pose = {5.0, 0.0, 0.0};
    const auto s = tasks::perform_grasp(scene, req, 30 + i);
    images.push_back(s.frame.pressure);
    times.push_back(0.01 * i);
    sh.x_n.col(i) = s.frame.shear_n.row(0).transpose();
    sh.y_n.col(i) = s.frame.shear_n.row(1).transpose();
    // Independent of the channels: the weight hangs on the pads' friction, +y down, -y up.
    const double weight_n = req.object.mass_kg() * 9.81;
    EXPECT_NEAR(sh.y_n.col(i).sum(), i < 2 ? weight_n : -weight_n, 0.1 * weight_n) << "grasp " << i;
  }
  dir.write("updown.csv", io::format_tactile_csv(TactileSeries::from_images(images, times), &sh));
  auto r = dir.run("similarity --frames updown.csv --out p.csv");
  ASSERT_EQ(r.status, 0) << r.err;
  const Eigen::MatrixXd p = matrix_of(dir, "p.csv");
  r = dir.run("similarity --frames updown.csv --channels both --out b.csv");
  ASSERT_EQ(r.status, 0) << r.err;
  const Eigen::MatrixXd b = matrix_of(dir, "b.csv");
  std::cout << "[ measured ] normalized similarity down/down, down/up: pressure " << normalized(p, 0, 1) << ", "
            << normalized(p, 0, 2) << "; both " << normalized(b, 0, 1) << ", " << normalized(b, 0, 2) << "\n";
  // The weight's traction is small beside the grip's pressure (about 0.1 kPa against 2 kPa), so
  // every pair stays alike; but with shear, up and down are several times further apart than with
  // the pressures alone (measured 4.8 x), while grasps the same way up stay as alike as before.
  EXPECT_GT(1.0 - normalized(b, 0, 2), 3.0 * (1.0 - normalized(p, 0, 2)));
  EXPECT_GT(1.0 - normalized(b, 1, 3), 3.0 * (1.0 - normalized(p, 1, 3)));
  EXPECT_LT(1.0 - normalized(b, 0, 1), 0.1 * (1.0 - normalized(b, 0, 2)));
  EXPECT_LT(1.0 - normalized(b, 2, 3), 0.1 * (1.0 - normalized(b, 0, 2)));
  // PCA with shear: the first direction is the shear along y, the weight's, up against down.
  r = dir.run("pca --frames updown.csv --components 1 --channels both --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const Json pca = Json::parse(r.out);
  double on_shear_y = 0;
  for (int k = 64; k < 96; ++k) on_shear_y += std::pow(pca["components"][0][k].get<double>(), 2);
  EXPECT_GT(on_shear_y, 0.5);
  EXPECT_GT(pca["explained_variance_ratio"][0].get<double>(), 0.5);
}

std::string scene_text(const std::string& sensor) {
  return "name = \"s\"\n[table]\nheight_m = 0.75\n[gripper]\nposition_m = [0, 0, 1.05]\n[tactile]\nsensor = \"" + sensor +
         "\"\n[[object]]\nname = \"screwdriver\"\nin_hand = [5, 0, 0]\n";
}

// Three grasps at -30 deg, then three at +30 deg (other seeds), as one series; with the sensor's
// shear columns when it has them.
void write_grasp_series(const Scratch& dir, const std::string& sensor, const std::string& out) {
  dir.write("scene.toml", scene_text(sensor));
  const auto scene = scene::load_scene_file(dir.path("scene.toml"));
  std::vector<TactileImage> images;
  std::vector<double> times;
  std::vector<Eigen::Matrix2Xd> shear;
  for (int i = 0; i < 6; ++i) {
    tasks::GraspRequest req;
    req.object = scene::load_object("screwdriver");
    const double a = i < 3 ? -30.0 : 30.0;
    req.pose = {5.0 * std::cos(a * M_PI / 180.0), 5.0 * std::sin(a * M_PI / 180.0), a};
    const auto s = tasks::perform_grasp(scene, req, 20 + i);
    images.push_back(s.frame.pressure);
    shear.push_back(s.frame.shear_n);
    times.push_back(0.02 * i);
  }
  const TactileSeries series = TactileSeries::from_images(images, times);
  if (shear.front().cols() == 0) {
    dir.write(out, io::format_tactile_csv(series));
    return;
  }
  io::ShearSeries sh{Eigen::MatrixXd(series.cells(), 6), Eigen::MatrixXd(series.cells(), 6)};
  for (int i = 0; i < 6; ++i) {
    sh.x_n.col(i) = shear[static_cast<std::size_t>(i)].row(0).transpose();
    sh.y_n.col(i) = shear[static_cast<std::size_t>(i)].row(1).transpose();
  }
  dir.write(out, io::format_tactile_csv(series, &sh));
}

void expect_two_grasp_groups(const Scratch& dir, const std::string& file, const std::string& channels, int features) {
  SCOPED_TRACE(file + " --channels " + channels);
  auto r = dir.run("pca --frames " + file + " --components 1 --channels " + channels + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const Json pca = Json::parse(r.out);
  EXPECT_EQ(pca["cells"], features);
  EXPECT_EQ(pca["components"][0].size(), static_cast<std::size_t>(features));
  // Two poses, 30 deg apart each way: the first component is the difference between them.
  EXPECT_GT(pca["explained_variance_ratio"][0].get<double>(), 0.5);

  r = dir.run("similarity --frames " + file + " --channels " + channels + " --out s.csv");
  ASSERT_EQ(r.status, 0) << r.err;
  const Eigen::MatrixXd s = matrix_of(dir, "s.csv");
  for (int i : {0, 1, 3, 4}) {
    const int same = i + 1, other = i < 3 ? i + 3 : i - 3;
    EXPECT_GT(normalized(s, i, same), normalized(s, i, other)) << "frame " << i;
  }

  r = dir.run("phases --frames " + file + " --k 2 --channels " + channels + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(Json::parse(r.out)["series"][0]["phase_of_row"], Json::parse("[0,0,0,1,1,1]"));
}

TEST(SensorAnalysis, Fine16x16FramesRunThroughPcaSimilarityAndPhases) {
  Scratch dir;
  write_grasp_series(dir, "fine-16x16", "fine.csv");
  EXPECT_THAT(dir.read("fine.csv"), HasSubstr("# cell_centers_cm p0:"));
  EXPECT_THAT(dir.read("fine.csv"), Not(HasSubstr("shear_x_")));  // the preset has no shear channels
  expect_two_grasp_groups(dir, "fine.csv", "pressure", 2 * 16 * 16);
}

TEST(SensorAnalysis, Triaxial4x4FramesRunThroughPcaSimilarityAndPhasesWithShear) {
  Scratch dir;
  write_grasp_series(dir, "triaxial-4x4", "tri.csv");
  EXPECT_THAT(dir.read("tri.csv"), HasSubstr(",shear_x_p0_r0_c0,"));
  EXPECT_THAT(dir.read("tri.csv"), HasSubstr(",shear_y_p1_r3_c3\n"));
  expect_two_grasp_groups(dir, "tri.csv", "pressure", 2 * 4 * 4);
  expect_two_grasp_groups(dir, "tri.csv", "both", 3 * 2 * 4 * 4);
}

TEST(SensorAnalysis, Triaxial4x4DatasetLocalizesBetterThanTheMeanPose) {
  Scratch dir;
  dir.write("tri.toml", scene_text("triaxial-4x4"));
  auto r = dir.run("grasps --object screwdriver --count 16 --scene tri.toml --seed 2 --out data.jsonl --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const io::GraspDataset data = io::read_grasp_dataset(dir.path("data.jsonl"));
  ASSERT_EQ(data.layout->pads[0].rows, 4);
  // The error of placing every grasp at the mean true position.
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& g : data.grasps) mean += Eigen::Vector2d(g.true_pose->x_cm, g.true_pose->y_cm) / 16.0;
  double baseline_cm = 0;
  for (const auto& g : data.grasps) baseline_cm += (Eigen::Vector2d(g.true_pose->x_cm, g.true_pose->y_cm) - mean).norm() / 16.0;
  r = dir.run("localize --data data.jsonl --method voting --cv loo --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const Json loc = Json::parse(r.out);
  EXPECT_LT(loc["failed"].get<int>(), 4);
  EXPECT_LT(loc["mean_position_error_cm"].get<double>(), baseline_cm) << "baseline " << baseline_cm << " cm";
}

}  // namespace
}  // namespace tactus
