#include "algorithms/localization/synthetic.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tactus::localization {

namespace {

// Distance from q to the segment a-b, and the parameter t in [0, 1] of the nearest point.
double segment_distance(const Eigen::Vector2d& q, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                        double& t) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  t = len2 > 0.0 ? std::clamp((q - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (q - (a + t * ab)).norm();
}

Eigen::Vector2d neighbor(const PadLayout& pl, int r, int c) { return pl.cell_centers_m.col(r * pl.cols + c); }

}  // namespace

std::vector<std::string> synthetic_tool_names() {
  return {"tapered-handle", "knob-handle", "handle", "tape"};
}

SyntheticTool synthetic_tool(const std::string& name) {
  SyntheticTool t;
  t.name = name;
  const SyntheticCapsule handle{{-0.20, 0.0}, {0.0, 0.0}, 0.012, 0.012, 20.0, 20.0};
  if (name == "tapered-handle") {
    t.capsules.push_back({{-0.20, 0.0}, {0.0, 0.0}, 0.008, 0.014, 14.0, 26.0});
    t.grip_point_m = {-0.10, 0.0};
  } else if (name == "knob-handle" || name == "handle") {
    t.capsules.push_back(handle);
    if (name == "knob-handle") t.capsules.push_back({{0.0, 0.0}, {0.0, 0.0}, 0.022, 0.022, 35.0, 35.0});
    t.grip_point_m = {-0.06, 0.0};
  } else if (name == "tape") {
    t.symmetry_deg = 180.0;
    t.capsules.push_back({{-0.025, 0.0}, {0.025, 0.0}, 0.014, 0.014, 25.0, 25.0});
    t.angle_min_deg = -90.0;
    t.angle_max_deg = 90.0;
  } else {
    std::string list;
    for (const auto& n : synthetic_tool_names()) list += (list.empty() ? "" : "|") + n;
    throw std::invalid_argument("unknown synthetic tool '" + name + "'; choose " + list);
  }
  return t;
}

double synthetic_pressure_kpa(const SyntheticTool& tool, const Se2& pose, const Eigen::Vector2d& q_m) {
  const Eigen::Vector2d q = pose.inverse().apply(q_m);
  double p = 0.0;
  for (const auto& c : tool.capsules) {
    double t = 0.0;
    const double d = segment_distance(q, c.a_m, c.b_m, t);
    const double u = d / (c.half_width_a_m + t * (c.half_width_b_m - c.half_width_a_m));
    if (u < 1.0) p = std::max(p, (c.peak_a_kpa + t * (c.peak_b_kpa - c.peak_a_kpa)) * (1.0 - u * u));
  }
  return p;
}

TactileImage synthetic_image(const SyntheticTool& tool, const Se2& pose,
                             std::shared_ptr<const SensorLayout> layout, const SyntheticNoise& noise,
                             Rng& rng, int subsamples) {
  TactileImage img(layout);
  Se2 pressed = pose;
  if (noise.pose_sd_m > 0.0 || noise.pose_sd_rad > 0.0) {
    pressed.x += noise.pose_sd_m * rng.normal();
    pressed.y += noise.pose_sd_m * rng.normal();
    pressed.theta = wrap_angle(pressed.theta + noise.pose_sd_rad * rng.normal());
  }
  const int s = std::max(1, subsamples);
  for (int p = 0; p < layout->pad_count(); ++p) {
    const PadLayout& pl = layout->pads[p];
    for (int r = 0; r < pl.rows; ++r) {
      for (int c = 0; c < pl.cols; ++c) {
        const int i = r * pl.cols + c;
        const Eigen::Vector2d center = pl.cell_centers_m.col(i);
        // One step to a neighbouring cell along the columns and the rows (its sign does not
        // matter: the subsamples lie symmetrically about the centre).
        const Eigen::Vector2d ex = pl.cols > 1 ? neighbor(pl, r, c + 1 < pl.cols ? c + 1 : c - 1) - center
                                               : Eigen::Vector2d(0.02, 0.0);
        const Eigen::Vector2d ey = pl.rows > 1 ? neighbor(pl, r + 1 < pl.rows ? r + 1 : r - 1, c) - center
                                               : Eigen::Vector2d(0.0, 0.02);
        double sum = 0.0;
        for (int a = 0; a < s; ++a) {
          for (int b = 0; b < s; ++b) {
            const double fa = (a + 0.5) / s - 0.5, fb = (b + 0.5) / s - 0.5;
            sum += synthetic_pressure_kpa(tool, pressed, center + fa * ex + fb * ey);
          }
        }
        img.at(p, r, c) = sum / (s * s);
      }
    }
  }
  if (noise.pressure_sd_kpa > 0.0 || noise.gain_sd > 0.0) {
    for (Eigen::Index i = 0; i < img.pressure_kpa.size(); ++i) {
      const double gain = 1.0 + noise.gain_sd * rng.normal();
      img.pressure_kpa[i] = std::max(0.0, gain * img.pressure_kpa[i] + noise.pressure_sd_kpa * rng.normal());
    }
  }
  return img;
}

Se2 random_grasp_pose(const SyntheticTool& tool, Rng& rng) {
  const double ox = rng.uniform(-tool.offset_m, tool.offset_m);
  const double oy = rng.uniform(-tool.offset_m, tool.offset_m);
  const double phi = wrap_angle(deg_to_rad(rng.uniform(tool.angle_min_deg, tool.angle_max_deg)));
  const Se2 turn{0.0, 0.0, phi};
  const Eigen::Vector2d t = Eigen::Vector2d(ox, oy) - turn.apply(tool.grip_point_m);
  return {t.x(), t.y(), phi};
}

}  // namespace tactus::localization
