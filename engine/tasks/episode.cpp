#include "engine/tasks/episode.hpp"

#include <cmath>

#include "algorithms/common/error.hpp"
#include "engine/sensors/tactile_sensor.hpp"
#include "engine/tasks/scrape_control.hpp"
#include "engine/world/world.hpp"

namespace tactus::tasks {

std::string episode_status_name(EpisodeStatus s) {
  switch (s) {
    case EpisodeStatus::kOk: return "ok";
    case EpisodeStatus::kDiverged: return "diverged";
    case EpisodeStatus::kLostObject: return "lost-object";
  }
  return "?";
}

EpisodeRunner::EpisodeRunner(const Skill& skill, scene::SceneSpec scene, EpisodeOptions options)
    : skill_(skill), scene_(std::move(scene)), options_(options) {
  check_skill_fits_scene(skill_, scene_);
}

bool bodies_finite_and_slow(const world::World& w, double max_speed_mps) {
  for (const auto& b : w.bodies()) {
    if (b->body->isStaticObject()) continue;
    const Eigen::Vector3d p = b->com_pose().translation();
    const Eigen::Vector3d v = b->linear_velocity();
    if (!p.allFinite() || !v.allFinite() || v.norm() > max_speed_mps) return false;
  }
  return true;
}

// The loop itself is ScrapeControl's, stepped with zero corrections from frame to frame.
EpisodeResult EpisodeRunner::run(const Eigen::VectorXd& theta, std::uint64_t seed, bool keep_trace) const {
  if (theta.size() != skill_.feedback_size()) {
    throw InputError("episode: " + std::to_string(theta.size()) + " feedback weights given, the skill has " +
                     std::to_string(skill_.feedback_size()));
  }
  ScrapeControl control(skill_, scene_, options_);
  control.reset(theta, seed);
  const int k = skill_.components();
  EpisodeResult result;
  EpisodeTrace& tr = result.trace;
  const double frame_dt = control.sensor().frame_period_s();
  const auto frames_expected = static_cast<Eigen::Index>(std::ceil((control.duration_s() + options_.extra_s) / frame_dt)) + 2;
  if (keep_trace) {
    tr.sensed.resize(k, frames_expected);
    tr.desired.resize(k, frames_expected);
    tr.hand_m.resize(3, frames_expected);
    tr.target_m.resize(3, frames_expected);
  }
  while (!control.done()) {
    const int frames_before = control.frames();
    const ScrapeStep s = control.step();
    // A step ends right after the physics step that published its frame: the state is the frame's.
    if (keep_trace && s.frames > 0 && frames_before < frames_expected) {
      const auto c = static_cast<Eigen::Index>(frames_before);
      const sensors::TactileFrame& f = control.frame();
      tr.t_s.push_back(f.t);
      tr.sensed.col(c) = control.sensed();
      tr.desired.col(c) = control.desired();
      tr.hand_m.col(c) = control.hand_pose().translation();
      tr.target_m.col(c) = control.target().translation();
      tr.normal_force_n.push_back(f.normal_force_n[0] + f.normal_force_n[1]);
    }
  }
  if (keep_trace) {
    const auto n = static_cast<Eigen::Index>(tr.t_s.size());
    tr.sensed.conservativeResize(k, n);
    tr.desired.conservativeResize(k, n);
    tr.hand_m.conservativeResize(3, n);
    tr.target_m.conservativeResize(3, n);
  }
  result.status = control.status();
  result.message = control.message();
  result.frames = control.frames();
  result.simulated_s = control.world().time_s();
  result.reward = control.reward();
  return result;
}

}  // namespace tactus::tasks
