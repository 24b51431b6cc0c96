#include "engine/tasks/scrape_demo.hpp"

#include <algorithm>
#include <cmath>

#include "algorithms/common/angles.hpp"
#include "algorithms/common/error.hpp"

namespace tactus::tasks {

namespace {

// Minimum-jerk blend 0 -> 1, the smooth profile of human point-to-point reaching.
double min_jerk(double s) {
  s = std::clamp(s, 0.0, 1.0);
  return s * s * s * (10.0 + s * (-15.0 + 6.0 * s));
}

}  // namespace

double touching_hand_height_m(const world::World& world) {
  const world::SimBody* tool = world.held_object();
  if (tool == nullptr) throw InputError("the scraping task needs a tool held in the hand (scene has no in_hand object)");
  const Eigen::Vector3d hand = world.gripper().hand_pose().translation();
  const double below = hand.z() - tool->lowest_z_m();
  const Eigen::Vector3d at = tool->frame_pose().translation();
  return world.surface_height_m(at.x(), at.y()) + below;
}

ScrapeDemonstration::ScrapeDemonstration(const world::World& world, const ScrapeScript& s, Rng& rng) {
  start_ = world.gripper().hand_pose();
  const auto scaled = [&](double d) { return d * (1.0 + rng.uniform(-s.timing_jitter, s.timing_jitter)); };
  t_pause_ = s.pause_s;
  t_approach_ = t_pause_ + scaled(s.approach_s);
  t_scrape_ = t_approach_ + scaled(s.scrape_s);
  t_retreat_ = t_scrape_ + scaled(s.retreat_s);
  t_end_ = t_retreat_ + s.pause_s;

  Eigen::Vector3d dir(s.direction.x(), s.direction.y(), 0.0);
  dir.normalize();
  side_ = Eigen::Vector3d::UnitZ().cross(dir);
  p_start_ = start_.translation();
  const double offset_along = rng.uniform(-s.path_jitter_m, s.path_jitter_m);
  const double offset_side = rng.uniform(-s.path_jitter_m, s.path_jitter_m);
  const double depth = s.press_depth_m + rng.uniform(-s.depth_jitter_m, s.depth_jitter_m);
  const double length = s.scrape_length_m + rng.uniform(-2.0 * s.path_jitter_m, 2.0 * s.path_jitter_m);
  p_down_ = p_start_ + offset_along * dir + offset_side * side_;
  p_down_.z() = touching_hand_height_m(world) - depth;
  p_end_ = p_down_ + length * dir;
  for (int k = 0; k < 2; ++k) {
    wobble_amp_[k] = s.wobble_m * rng.uniform(0.3, 1.0);
    wobble_freq_hz_[k] = rng.uniform(0.2, 0.8) * (k + 1);
    wobble_phase_[k] = rng.uniform(0.0, 2.0 * kPi);
  }
}

Eigen::Isometry3d ScrapeDemonstration::target_at(double t) const {
  Eigen::Vector3d p;
  if (t < t_pause_) {
    p = p_start_;
  } else if (t < t_approach_) {
    p = p_start_ + min_jerk((t - t_pause_) / (t_approach_ - t_pause_)) * (p_down_ - p_start_);
  } else if (t < t_scrape_) {
    const double u = (t - t_approach_) / (t_scrape_ - t_approach_);
    p = p_down_ + min_jerk(u) * (p_end_ - p_down_);
    // The hand wanders sideways a little, more in the middle of the stroke.
    double wobble = 0;
    for (int k = 0; k < 2; ++k) wobble += wobble_amp_[k] * std::sin(2.0 * kPi * wobble_freq_hz_[k] * (t - t_approach_) + wobble_phase_[k]);
    p += std::sin(kPi * u) * wobble * side_;
  } else if (t < t_retreat_) {
    // Lift first, then travel back: the height leads the horizontal return.
    const double u = (t - t_scrape_) / (t_retreat_ - t_scrape_);
    p = p_end_ + min_jerk(u) * (p_start_ - p_end_);
    p.z() = p_end_.z() + min_jerk(1.6 * u) * (p_start_.z() - p_end_.z());
  } else {
    p = p_start_;
  }
  Eigen::Isometry3d target = start_;
  target.translation() = p;
  return target;
}

}  // namespace tactus::tasks
