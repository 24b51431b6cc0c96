#include "engine/tasks/episode.hpp"

#include <cmath>

#include "algorithms/common/angles.hpp"
#include "algorithms/common/error.hpp"
#include "algorithms/dmp/coupled_dmp.hpp"
#include "algorithms/tactile/alignment.hpp"
#include "engine/sensors/tactile_sensor.hpp"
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
  bool held = false;
  for (const auto& o : scene_.objects) held = held || o.in_hand.has_value();
  if (!held) throw InputError("scene '" + scene_.name + "' has no object held in the hand; the skill needs its tool");
  const auto layout = sensors::make_layout(scene_.tactile, scene_.gripper.pad_shift_m);
  if (layout->total_cells() != skill_.layout->total_cells()) {
    throw InputError("scene '" + scene_.name + "' has " + std::to_string(layout->total_cells()) +
                     " tactile cells, the skill was built for " + std::to_string(skill_.layout->total_cells()));
  }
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

EpisodeResult EpisodeRunner::run(const Eigen::VectorXd& theta, std::uint64_t seed, bool keep_trace) const {
  if (theta.size() != skill_.feedback_size()) {
    throw InputError("episode: " + std::to_string(theta.size()) + " feedback weights given, the skill has " +
                     std::to_string(skill_.feedback_size()));
  }
  world::World world(scene_, seed);
  sensors::TactileSensor sensor(world, scene_.tactile);
  const int k = skill_.components();
  const ImageWarper warper(sensor.layout());

  // Localize once, on the first image of the episode (the tool stays put in the hand).
  const world::SimBody& tool = *world.held_object();
  const scene::InHandPose start_pose = world.in_hand_pose(tool);
  const Se2 true_start{0.01 * start_pose.x_cm, 0.01 * start_pose.y_cm, deg_to_rad(start_pose.angle_deg)};
  // Only a voting skill reads the first image here; the others leave the sensor's schedule alone.
  const Se2 motion = alignment_motion_for(
      skill_, skill_.alignment == Alignment::kVoting ? first_image_pose(skill_, sensor.read_now().pressure, true_start) : true_start);
  const Eigen::Vector3d tool_in_hand_start = (world.gripper().hand_pose().inverse() * tool.frame_pose()).translation();

  dmp::CoupledDmp coupled(skill_.motion, skill_.sensory,
                          dmp::FeedbackWeights(skill_.motion.kernels(), skill_.sensory.dims(), skill_.motion.dims()));
  coupled.set_phase_weights(theta, skill_.phases);
  dmp::CoupledDmpState state = coupled.start(skill_.motion.execution(), world.dt());
  const double duration = skill_.motion.demo_duration_s();
  const double frame_dt = sensor.frame_period_s();

  Eigen::VectorXd aligned(sensor.layout()->total_cells()), sensed(k), raw(k), deviation(k);
  // Before the first frame the hand feels what it felt at the start of the demonstrations.
  sensed = state.desired_sensation;
  const double smoothing = options_.sensed_filter_s > 0 ? 1.0 - std::exp(-frame_dt / options_.sensed_filter_s) : 1.0;
  EpisodeResult result;
  EpisodeTrace& tr = result.trace;
  const auto frames_expected = static_cast<Eigen::Index>(std::ceil((duration + options_.extra_s) / frame_dt)) + 2;
  if (keep_trace) {
    tr.sensed.resize(k, frames_expected);
    tr.desired.resize(k, frames_expected);
    tr.hand_m.resize(3, frames_expected);
    tr.target_m.resize(3, frames_expected);
  }
  double squared_deviation_time = 0.0;
  sensor.add_listener([&](const sensors::TactileFrame& f) {
    warper.warp(f.pressure.pressure_kpa, motion, aligned);
    sensed_components(skill_, aligned, raw);
    sensed += smoothing * (raw - sensed);
    deviation = sensed - state.desired_sensation;
    squared_deviation_time += deviation.squaredNorm() * frame_dt;
    if (keep_trace && result.frames < frames_expected) {
      const auto c = static_cast<Eigen::Index>(result.frames);
      tr.t_s.push_back(f.t);
      tr.sensed.col(c) = sensed;
      tr.desired.col(c) = state.desired_sensation;
      tr.hand_m.col(c) = world.gripper().hand_pose().translation();
      tr.target_m.col(c) = world.gripper().target().translation();
      tr.normal_force_n.push_back(f.normal_force_n[0] + f.normal_force_n[1]);
    }
    ++result.frames;
  });

  Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
  target.linear() = skill_.hand_orientation.toRotationMatrix();
  const auto steps = static_cast<long long>(std::llround((duration + options_.extra_s) / world.dt()));
  for (long long i = 0; i < steps; ++i) {
    coupled.step(sensed, state);
    target.translation() = state.position;
    world.gripper().set_target(target);
    world.step();
    if (i % 10 == 0) {
      if (!bodies_finite_and_slow(world, options_.max_speed_mps)) {
        result.status = EpisodeStatus::kDiverged;
        result.message = "physics diverged at t = " + std::to_string(world.time_s()) + " s";
        break;
      }
      const Eigen::Vector3d in_hand = (world.gripper().hand_pose().inverse() * tool.frame_pose()).translation();
      if ((in_hand - tool_in_hand_start).norm() > options_.max_slip_m) {
        result.status = EpisodeStatus::kLostObject;
        result.message = "the tool slipped " + std::to_string((in_hand - tool_in_hand_start).norm() * 100) + " cm in the hand at t = " +
                         std::to_string(world.time_s()) + " s";
        break;
      }
    }
  }
  if (keep_trace) {
    const auto n = static_cast<Eigen::Index>(tr.t_s.size());
    tr.sensed.conservativeResize(k, n);
    tr.desired.conservativeResize(k, n);
    tr.hand_m.conservativeResize(3, n);
    tr.target_m.conservativeResize(3, n);
  }
  result.simulated_s = world.time_s();
  result.reward = -squared_deviation_time / duration;
  return result;
}

}  // namespace tactus::tasks
