#include "engine/tasks/scrape_control.hpp"

#include <cmath>
#include <limits>

#include "algorithms/common/angles.hpp"
#include "algorithms/common/error.hpp"
#include "engine/robot/scene_robot.hpp"

namespace tactus::tasks {

void check_skill_fits_scene(const Skill& skill, const scene::SceneSpec& scene) {
  bool held = false;
  for (const auto& o : scene.objects) held = held || o.in_hand.has_value();
  if (!held) throw InputError("scene '" + scene.name + "' has no object held in the hand; the skill needs its tool");
  const auto layout = sensors::make_layout(scene.tactile, scene.gripper.pad_shift_m);
  if (layout->total_cells() != skill.layout->total_cells()) {
    throw InputError("scene '" + scene.name + "' has " + std::to_string(layout->total_cells()) +
                     " tactile cells, the skill was built for " + std::to_string(skill.layout->total_cells()));
  }
}

ScrapeControl::ScrapeControl(const Skill& skill, scene::SceneSpec scene, EpisodeOptions options)
    : skill_(skill), scene_(std::move(scene)), options_(options) {
  check_skill_fits_scene(skill_, scene_);
}

// The sensor listens to the world: it goes first.
ScrapeControl::~ScrapeControl() {
  sensor_.reset();
  arm_.reset();
}

void ScrapeControl::set_max_correction_m(double m) {
  if (!std::isfinite(m) || m < 0) throw InputError("scrape control: max_correction_m must be finite and >= 0, got " + std::to_string(m));
  max_correction_m_ = m;
}

void ScrapeControl::reset(const Eigen::VectorXd& theta, std::uint64_t seed) {
  if (theta.size() != skill_.feedback_size()) {
    throw InputError("scrape control: " + std::to_string(theta.size()) + " feedback weights given, the skill has " +
                     std::to_string(skill_.feedback_size()));
  }
  sensor_.reset();
  arm_.reset();
  world_ = std::make_unique<world::World>(scene_, seed);
  arm_ = robot::attach_scene_robot(*world_);
  sensor_ = std::make_unique<sensors::TactileSensor>(*world_, scene_.tactile);
  const int k = skill_.components();
  warper_ = std::make_unique<ImageWarper>(sensor_->layout());

  // Localize once, on the first image of the episode (the tool stays put in the hand).
  tool_ = world_->held_object();
  const scene::InHandPose start_pose = world_->in_hand_pose(*tool_);
  const Se2 true_start{0.01 * start_pose.x_cm, 0.01 * start_pose.y_cm, deg_to_rad(start_pose.angle_deg)};
  // Only a voting skill reads the first image here; the others leave the sensor's schedule alone.
  motion_ = alignment_motion_for(
      skill_, skill_.alignment == Alignment::kVoting ? first_image_pose(skill_, sensor_->read_now().pressure, true_start) : true_start);
  tool_in_hand_start_ = (world_->gripper().hand_pose().inverse() * tool_->frame_pose()).translation();

  coupled_ = std::make_unique<dmp::CoupledDmp>(
      skill_.motion, skill_.sensory, dmp::FeedbackWeights(skill_.motion.kernels(), skill_.sensory.dims(), skill_.motion.dims()));
  coupled_->set_phase_weights(theta, skill_.phases);
  state_ = coupled_->start(skill_.motion.execution(), world_->dt());
  duration_s_ = skill_.motion.demo_duration_s();
  frame_dt_ = sensor_->frame_period_s();

  aligned_.resize(sensor_->layout()->total_cells());
  raw_.resize(k);
  deviation_.resize(k);
  // Before the first frame the hand feels what it felt at the start of the demonstrations.
  sensed_ = state_.desired_sensation;
  smoothing_ = options_.sensed_filter_s > 0 ? 1.0 - std::exp(-frame_dt_ / options_.sensed_filter_s) : 1.0;
  squared_deviation_time_ = 0.0;
  frames_ = 0;
  steps_done_ = 0;
  steps_total_ = std::llround((duration_s_ + options_.extra_s) / world_->dt());
  done_ = steps_total_ <= 0;
  status_ = EpisodeStatus::kOk;
  message_.clear();
  target_ = Eigen::Isometry3d::Identity();
  target_.linear() = skill_.hand_orientation.toRotationMatrix();
  sensor_->add_listener([this](const sensors::TactileFrame& f) { on_frame(f); });
}

void ScrapeControl::on_frame(const sensors::TactileFrame& f) {
  warper_->warp(f.pressure.pressure_kpa, motion_, aligned_);
  sensed_components(skill_, aligned_, raw_);
  sensed_ += smoothing_ * (raw_ - sensed_);
  deviation_ = sensed_ - state_.desired_sensation;
  const double squared_deviation = deviation_.squaredNorm() * frame_dt_;
  squared_deviation_time_ += squared_deviation;
  frame_reward_ -= squared_deviation / duration_s_;
  ++frames_;
}

bool ScrapeControl::check_health() {
  if (!bodies_finite_and_slow(*world_, options_.max_speed_mps)) {
    status_ = EpisodeStatus::kDiverged;
    message_ = "physics diverged at t = " + std::to_string(world_->time_s()) + " s";
    return false;
  }
  const Eigen::Vector3d in_hand = (world_->gripper().hand_pose().inverse() * tool_->frame_pose()).translation();
  if ((in_hand - tool_in_hand_start_).norm() > options_.max_slip_m) {
    status_ = EpisodeStatus::kLostObject;
    message_ = "the tool slipped " + std::to_string((in_hand - tool_in_hand_start_).norm() * 100) + " cm in the hand at t = " +
               std::to_string(world_->time_s()) + " s";
    return false;
  }
  return true;
}

ScrapeStep ScrapeControl::step(const Eigen::Vector3d& correction_m) {
  if (!started()) throw InputError("scrape control: step before reset");
  if (done_) throw InputError("scrape control: step after the episode ended (" + episode_status_name(status_) + "); reset first");
  if (!correction_m.allFinite()) throw InputError("scrape control: the target correction must be finite");
  const Eigen::Vector3d c = correction_m.cwiseMax(-max_correction_m_).cwiseMin(max_correction_m_);
  const bool corrected = (c.array() != 0.0).any();
  const int frames_before = frames_;
  frame_reward_ = 0.0;
  while (steps_done_ < steps_total_) {
    coupled_->step(sensed_, state_);
    target_.translation() = state_.position;
    // Only a real correction touches the target, so that zeros give EpisodeRunner's bytes.
    if (corrected) target_.translation() += c;
    world_->gripper().set_target(target_);
    world_->step();
    const long long i = steps_done_++;
    if (i % 10 == 0 && !check_health()) {
      done_ = true;
      break;
    }
    if (frames_ != frames_before) break;
  }
  if (steps_done_ >= steps_total_) done_ = true;
  return {frame_reward_, frames_ - frames_before, done_};
}

int ScrapeControl::action_phase() const {
  const auto& basis = skill_.motion.basis();
  Eigen::Index best = 0;
  double best_d = std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < basis.size(); ++i) {
    const double d = basis.widths()[i] * (state_.z - basis.centres()[i]) * (state_.z - basis.centres()[i]);
    if (d < best_d) {
      best_d = d;
      best = i;
    }
  }
  const int p = skill_.phases.phase_of(best);
  return p == dmp::PhaseMap::kNoPhase ? skill_.phase_count() : p;
}

}  // namespace tactus::tasks
