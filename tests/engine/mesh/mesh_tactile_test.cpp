// Mesh objects under the tactile model: a gripped mesh handle lights a band along its axis (as the
// convex screwdriver does in tests/engine/sensors), and the rays hit the original triangles, so a
// ridged handle's image shows its ridges where a smooth handle's does not.
// tactus-test-labels: slow
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

#include "algorithms/common/angles.hpp"
#include "engine/scene/scene_spec.hpp"
#include "engine/sensors/ray_cast.hpp"
#include "engine/sensors/sensor_file.hpp"
#include "engine/sensors/tactile_sensor.hpp"
#include "engine/tasks/grasp.hpp"
#include "tests/engine/mesh/mesh_files.hpp"

namespace tactus {
namespace {

struct Footprint {
  double angle_rad = 0;
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  int active = 0;
};

// Pressure-weighted principal axis and centroid of both pads' active cells (hand plane).
Footprint footprint(const TactileImage& img) {
  Footprint f;
  double w = 0;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  Eigen::Matrix2d second = Eigen::Matrix2d::Zero();
  for (int p = 0; p < img.layout->pad_count(); ++p) {
    const auto& pad = img.layout->pads[p];
    for (int k = 0; k < pad.cells(); ++k) {
      const double v = img.pressure_kpa[img.layout->pad_offset(p) + k];
      if (v <= 0) continue;
      ++f.active;
      w += v;
      mean += v * pad.cell_centers_m.col(k);
      second += v * pad.cell_centers_m.col(k) * pad.cell_centers_m.col(k).transpose();
    }
  }
  if (w <= 0) return f;
  mean /= w;
  const Eigen::Matrix2d cov = second / w - mean * mean.transpose();
  f.angle_rad = 0.5 * std::atan2(2 * cov(0, 1), cov(0, 0) - cov(1, 1));
  f.centroid = mean;
  return f;
}

// Summed pressure of each column of one pad's cells, keyed by the column's hand-plane x in mm.
std::map<long, double> column_profile(const TactileImage& img, int p) {
  std::map<long, double> cols;
  const auto& pad = img.layout->pads[p];
  for (int k = 0; k < pad.cells(); ++k) {
    cols[std::lround(1000 * pad.cell_centers_m(0, k))] += img.pressure_kpa[img.layout->pad_offset(p) + k];
  }
  return cols;
}

class MeshHandleBand : public ::testing::TestWithParam<double> {};

TEST_P(MeshHandleBand, FollowsTheHandleAxisAndLine) {
  const double angle = GetParam();
  tasks::GraspRequest req;
  req.object = scene::load_object("screwdriver_ridged");
  const double a = deg_to_rad(angle);
  // The handle's middle (6 cm behind the frame origin) near the pad centre.
  req.pose = {0.5 + 6.0 * std::cos(a), -1.0 + 6.0 * std::sin(a), angle};
  const auto s = tasks::perform_grasp(scene::load_scene("grasp"), req, 0);
  const Footprint f = footprint(s.frame.pressure);
  ASSERT_GE(f.active, 6);
  const double true_axis = deg_to_rad(s.outcome.true_pose.angle_deg);
  double err = std::abs(angle_diff(f.angle_rad, true_axis));
  err = std::min(err, kPi - err);
  EXPECT_LT(rad_to_deg(err), 10.0) << "band axis " << rad_to_deg(f.angle_rad) << " vs handle " << s.outcome.true_pose.angle_deg;
  const Eigen::Vector2d origin(0.01 * s.outcome.true_pose.x_cm, 0.01 * s.outcome.true_pose.y_cm);
  const Eigen::Vector2d dir(std::cos(true_axis), std::sin(true_axis));
  const Eigen::Vector2d d = f.centroid - origin;
  EXPECT_LT(std::abs(dir.x() * d.y() - dir.y() * d.x()), 0.01);
  EXPECT_GT(s.outcome.contact_count, 0);
}

INSTANTIATE_TEST_SUITE_P(Angles, MeshHandleBand, ::testing::Values(0.0, 30.0, 90.0, -45.0));

// Grips a 12 cm handle (radius 15 mm, optionally with 1.5 mm ridges every 40 mm) lying along the
// hand's x axis with its frame origin at x = 7 cm: its ridge crests (x = -10, -6, -2 cm in the
// object) lie at hand-plane x = -3, 1 and 5 cm, the grooves between them at -1 and 3 cm. Each pad's
// 20 mm columns sample that 40 mm period crest, groove, crest, ... (the two pads' columns are 1 cm
// apart). Returns both pads' column profiles.
std::array<std::map<long, double>, 2> grip_handle_profile(double ridge_m, const std::string& name) {
  const auto dir = testing::fresh_mesh_dir(name);
  testing::put(dir / "handle.obj", testing::handle_obj(-0.12, 0.0, 0.015, ridge_m, 0.04, 121, 32));
  testing::put(dir / "handle.toml", testing::mesh_object_toml("handle.obj", "mass_kg = 0.09\n"));
  tasks::GraspRequest req;
  req.object = scene::load_object_file(dir / "handle.toml");
  req.pose = {7.0, 0.0, 0.0};
  const auto s = tasks::perform_grasp(scene::load_scene("grasp"), req, 0);
  EXPECT_NEAR(s.outcome.true_pose.angle_deg, 0.0, 3.0);
  EXPECT_NEAR(s.outcome.true_pose.x_cm, 7.0, 0.3);
  return {column_profile(s.frame.pressure, 0), column_profile(s.frame.pressure, 1)};
}

// Within half a column (10 mm) of any of `centres` (mm).
bool near_any(long x, std::initializer_list<long> centres) {
  for (long c : centres) {
    if (std::abs(x - c) < 10) return true;
  }
  return false;
}

TEST(MeshRidges, ARidgedHandleShowsItsRidgesAndASmoothOneDoesNot) {
  const auto ridged = grip_handle_profile(0.0015, "ridged");
  const auto smooth = grip_handle_profile(0.0, "smooth");
  // Each column along the handle against the mean of its neighbours
  // 20 mm either side on the same pad: that compares a groove with the crests around it, and a
  // crest with the grooves, whatever the grip's slight tilt adds as a gradient along the handle.
  int grooves = 0, crests = 0, smooth_cols = 0;
  for (int p = 0; p < 2; ++p) {
    std::string text;
    for (const auto& [x, v] : ridged[p]) text += std::to_string(x) + ": " + std::to_string(v) + " / " + std::to_string(smooth[p].at(x)) + "\n";
    for (const auto& [x, v] : ridged[p]) {
      // Columns whose neighbours lie on the handle too (hand-plane x -50 .. 70 mm).
      if (x < -25 || x > 45) continue;
      const double around = 0.5 * (ridged[p].at(x - 20) + ridged[p].at(x + 20));
      if (near_any(x, {-10, 30})) {
        EXPECT_LT(v, 0.6 * around) << "groove at x = " << x << " mm, pad " << p << " (kPa per column, ridged / smooth):\n" << text;
        ++grooves;
      } else if (near_any(x, {-30, 10, 50})) {
        EXPECT_GT(v, 1.5 * around) << "crest at x = " << x << " mm, pad " << p << ":\n" << text;
        ++crests;
      }
      // The smooth handle presses its whole length evenly: no alternation along it.
      const double s = smooth[p].at(x), s_around = 0.5 * (smooth[p].at(x - 20) + smooth[p].at(x + 20));
      EXPECT_GT(s, 0.0) << text;
      EXPECT_NEAR(s / s_around, 1.0, 0.25) << "smooth handle at x = " << x << " mm, pad " << p << ":\n" << text;
      ++smooth_cols;
    }
    for (const auto& [x, v] : ridged[p]) {
      if (near_any(x, {-30, 10, 50}) && x > -45 && x < 55) {
        EXPECT_GT(v, 0.0) << "crest at " << x << ":\n" << text;
      }
    }
  }
  EXPECT_GE(grooves, 4);  // two grooves on each pad
  EXPECT_GE(crests, 1);
  EXPECT_GE(smooth_cols, 6);
}

// The tactile model casts a mesh's rays only as far as the foam reaches (engine/sensors
// pressure_model.cpp, MeshSurface::chord_until). Its penetration field equals one cast here the
// plain way: every foam sample, the whole line through every ray part of the held body, no culling.
class MeshFullCast : public ::testing::TestWithParam<const char*> {};

TEST_P(MeshFullCast, TheCulledPenetrationFieldEqualsTheFullCast) {
  scene::SceneSpec base = scene::load_scene("grasp");
  sensors::apply_sensor(sensors::load_sensor(GetParam()), base.tactile);
  tasks::GraspRequest req;
  req.object = scene::load_object("screwdriver_ridged");
  req.pose = {6.0, 0.5, 25.0};  // the handle's middle near the pad centre, turned
  const auto s = tasks::perform_grasp(base, req, 2);
  (void)s.sensor->read_now();
  const world::World& w = *s.world;
  const world::SimBody& body = *w.held_object();
  const std::vector<sensors::RayPart> parts = sensors::make_ray_parts(body.parts);
  const auto& gp = w.gripper().params();
  const double h = gp.foam_thickness_m;
  const sensors::PressureModel& model = s.sensor->model();
  int pressed_samples = 0;
  double deepest = 0;
  for (int pad = 0; pad < 2; ++pad) {
    const Eigen::MatrixXd& field = model.penetration_field(pad);
    const double inward = pad == 0 ? 1.0 : -1.0;
    const Eigen::Isometry3d body_in_pad = w.gripper().jaw(pad).frame_pose().inverse() * body.frame_pose();
    const Eigen::Vector2d origin = model.sample_origin_m(pad);
    const double dx = model.sample_spacing_x_m(pad), dy = model.sample_spacing_y_m(pad);
    Eigen::MatrixXd full = Eigen::MatrixXd::Zero(field.rows(), field.cols());
    for (int j = 0; j < field.rows(); ++j) {
      for (int i = 0; i < field.cols(); ++i) {
        const Eigen::Vector3d sample(origin.x() + i * dx, origin.y() + j * dy, -inward * h);  // on the backing
        if (std::abs(sample.x()) > 0.5 * gp.pad_size_x_m + 1e-9 || std::abs(sample.y()) > 0.5 * gp.pad_size_y_m + 1e-9) continue;
        for (const auto& part : parts) {
          const Eigen::Isometry3d pad_in_part = (body_in_pad * part.pose_in_body).inverse();
          double t_in = 0, t_out = 0;
          if (!sensors::intersect_line(part, pad_in_part * sample, pad_in_part.linear() * Eigen::Vector3d(0, 0, inward), t_in, t_out)) continue;
          if (t_out <= 0.0 || t_in >= h) continue;
          full(j, i) = std::max(full(j, i), h - std::max(t_in, 0.0));
        }
      }
    }
    pressed_samples += static_cast<int>((full.array() > 0).count());
    deepest = std::max(deepest, full.maxCoeff());
    // Only the sample origins' rounding differs (the model steps along a row): 1e-12 m at most.
    EXPECT_LT((field - full).cwiseAbs().maxCoeff(), 1e-12) << GetParam() << " pad " << pad;
  }
  EXPECT_GT(pressed_samples, 20);  // a real footprint, not two empty fields
  EXPECT_GT(deepest, 0.5e-3);
}

INSTANTIATE_TEST_SUITE_P(Sensors, MeshFullCast, ::testing::Values("thesis-8x8", "fine-16x16"));

}  // namespace
}  // namespace tactus
