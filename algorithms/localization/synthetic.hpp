#pragma once
// Synthetic tactile images of simple tools, for tests, benchmarks and trying the localization
// commands without the physics simulation. A tool is a set of capsules in its object frame (x
// along the handle); pressed into the pads, each gives a parabolic pressure profile across its
// axis, peak_kpa * max(0, 1 - (d / half_width)^2), d the distance from the capsule's segment in
// the hand plane; the image is the maximum over the capsules, averaged over each cell's area.
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "algorithms/common/rng.hpp"
#include "algorithms/common/se2.hpp"
#include "algorithms/tactile/tactile_image.hpp"

namespace tactus::localization {

struct SyntheticCapsule {
  Eigen::Vector2d a_m = Eigen::Vector2d::Zero();  // segment end points, object frame
  Eigen::Vector2d b_m = Eigen::Vector2d::Zero();
  double half_width_a_m = 0.012;  // contact half-width across the segment at a and at b
  double half_width_b_m = 0.012;
  double peak_a_kpa = 20.0;       // pressure on the segment at a and at b
  double peak_b_kpa = 20.0;
};

struct SyntheticTool {
  std::string name;
  double symmetry_deg = 0.0;
  std::vector<SyntheticCapsule> capsules;
  // Random grasps: the object-frame grip point lands within +-offset of the hand-plane origin,
  // the handle at an angle drawn uniformly from [angle_min, angle_max).
  Eigen::Vector2d grip_point_m = Eigen::Vector2d::Zero();
  double offset_m = 0.02;
  double angle_min_deg = -180.0;
  double angle_max_deg = 180.0;
};

// "tapered-handle": a 20 cm handle thickening towards the frame origin (contact half-width 0.8 to
//   1.4 cm, peak 14 to 26 kPa), gripped at its middle: every patch shows which way is thicker, so
//   the pose has no symmetry.
// "knob-handle": a uniform 20 cm handle ending in a harder, wider round knob at the origin,
//   gripped 6 cm from the knob, so the knob is on the pads.
// "handle": the uniform handle alone (long and uniform: 180-degree ambiguities).
// "tape": a 5 cm stripe centred on the origin (a roll of tape gripped across its diameter,
//   symmetric under half a turn).
SyntheticTool synthetic_tool(const std::string& name);  // throws invalid_argument naming the choices
std::vector<std::string> synthetic_tool_names();

struct SyntheticNoise {
  double pressure_sd_kpa = 0.0;  // additive Gaussian noise per cell
  double gain_sd = 0.0;          // relative per-cell gain error, drawn per image
  double pose_sd_m = 0.0;        // the pose actually pressed differs from the reported one
  double pose_sd_rad = 0.0;
};

// Pressure of the tool at `pose` (object frame in the hand plane) at hand-plane point q.
double synthetic_pressure_kpa(const SyntheticTool& tool, const Se2& pose, const Eigen::Vector2d& q_m);

// The image: every cell averaged over subsamples x subsamples points of its area (cell size from
// the spacing of neighbouring cell centres), then noise (rng only drawn when noise is non-zero),
// clamped at 0 kPa.
TactileImage synthetic_image(const SyntheticTool& tool, const Se2& pose,
                             std::shared_ptr<const SensorLayout> layout, const SyntheticNoise& noise,
                             Rng& rng, int subsamples = 4);

// A random in-hand pose of the tool as described in SyntheticTool.
Se2 random_grasp_pose(const SyntheticTool& tool, Rng& rng);

}  // namespace tactus::localization
