#include "app/skill_run_controller.hpp"

#include <cmath>

#include "algorithms/common/angles.hpp"
#include "algorithms/common/error.hpp"
#include "engine/sensors/tactile_sensor.hpp"
#include "engine/world/world.hpp"

namespace tactus::app {

SkillRunController::SkillRunController(SimSession& session, int history) : session_(session), history_(history) {}

SkillRunController::~SkillRunController() { detach(); }

double SkillRunController::progress() const {
  return steps_ > 0 ? std::min(1.0, static_cast<double>(steps_done_) / static_cast<double>(steps_)) : 0.0;
}

void SkillRunController::start(std::shared_ptr<const tasks::Skill> skill, const Eigen::VectorXd& theta, std::string label,
                               const std::string& scene, tasks::EpisodeOptions options) {
  if (!skill) throw InputError("skill run: no skill");
  if (theta.size() != skill->feedback_size()) {
    throw InputError("skill run: " + std::to_string(theta.size()) + " feedback weights given, the skill has " +
                     std::to_string(skill->feedback_size()));
  }
  stop();
  error_.clear();
  Pending p{std::move(skill), theta, std::move(label), scene.empty() ? session_.scene_source() : scene, options};
  if (p.scene == session_.scene_source()) {
    session_.reset();  // a fresh world, as an episode has
    begin(p);
  } else {
    session_.request_load(p.scene);
    pending_ = std::move(p);
  }
}

void SkillRunController::begin(const Pending& p) {
  world::World& world = session_.world();
  if (world.held_object() == nullptr) throw InputError("scene '" + world.spec().name + "' has no tool in the hand; the skill needs it");
  const auto layout = session_.sensor().layout();
  if (layout->total_cells() != p.skill->layout->total_cells()) {
    throw InputError("scene '" + world.spec().name + "' has " + std::to_string(layout->total_cells()) + " tactile cells, the skill " +
                     std::to_string(p.skill->layout->total_cells()));
  }
  skill_ = p.skill;
  label_ = p.label;
  options_ = p.options;
  const tasks::Skill& skill = *skill_;
  const int k = skill.components();
  warper_ = std::make_unique<ImageWarper>(layout);
  // Localize once, on the first image (the tool stays put in the hand), as the episode does.
  const world::SimBody& tool = *world.held_object();
  const scene::InHandPose start_pose = world.in_hand_pose(tool);
  const Se2 true_start{0.01 * start_pose.x_cm, 0.01 * start_pose.y_cm, deg_to_rad(start_pose.angle_deg)};
  motion_ = tasks::alignment_motion_for(
      skill, skill.alignment == tasks::Alignment::kVoting ? tasks::first_image_pose(skill, session_.sensor().read_now().pressure, true_start)
                                                          : true_start);
  tool_in_hand_start_ = (world.gripper().hand_pose().inverse() * tool.frame_pose()).translation();
  coupled_ = std::make_unique<dmp::CoupledDmp>(skill.motion, skill.sensory,
                                               dmp::FeedbackWeights(skill.motion.kernels(), skill.sensory.dims(), skill.motion.dims()));
  coupled_->set_phase_weights(p.theta, skill.phases);
  state_ = coupled_->start(skill.motion.execution(), world.dt());
  duration_s_ = skill.motion.demo_duration_s();
  frame_dt_ = session_.sensor().frame_period_s();
  aligned_.resize(layout->total_cells());
  raw_.resize(k);
  deviation_.resize(k);
  sensed_now_ = state_.desired_sensation;  // before the first frame: what the demonstrations felt at the start
  smoothing_ = options_.sensed_filter_s > 0 ? 1.0 - std::exp(-frame_dt_ / options_.sensed_filter_s) : 1.0;
  squared_deviation_time_ = 0.0;
  frames_ = 0;
  steps_ = std::llround((duration_s_ + options_.extra_s) / world.dt());
  steps_done_ = 0;
  target_ = Eigen::Isometry3d::Identity();
  target_.linear() = skill.hand_orientation.toRotationMatrix();
  sensed_.assign(static_cast<std::size_t>(k), Series(history_));
  desired_.assign(static_cast<std::size_t>(k), Series(history_));
  generation_ = session_.generation();
  hook_ = session_.add_pre_step_hook([this](world::World& w) { pre_step(w); });
  listener_ = session_.sensor().add_listener([this](const sensors::TactileFrame& f) { on_frame(f); });
  running_ = true;
  session_.set_running(true);
}

bool SkillRunController::check_last_step(const world::World& w) {
  // The episode checks after every tenth step; here the check of step i runs before step i + 1.
  if (steps_done_ == 0 || (steps_done_ - 1) % 10 != 0) return true;
  if (!tasks::bodies_finite_and_slow(w, options_.max_speed_mps)) {
    finish(tasks::EpisodeStatus::kDiverged, "physics diverged at t = " + std::to_string(w.time_s()) + " s");
    return false;
  }
  const world::SimBody& tool = *w.held_object();
  const Eigen::Vector3d in_hand = (w.gripper().hand_pose().inverse() * tool.frame_pose()).translation();
  if ((in_hand - tool_in_hand_start_).norm() > options_.max_slip_m) {
    finish(tasks::EpisodeStatus::kLostObject, "the tool slipped in the hand at t = " + std::to_string(w.time_s()) + " s");
    return false;
  }
  return true;
}

void SkillRunController::pre_step(world::World& w) {
  if (!running_ || generation_ != session_.generation()) return;
  if (!check_last_step(w)) return;
  if (steps_done_ >= steps_) {
    finish(tasks::EpisodeStatus::kOk, "");
    return;
  }
  coupled_->step(sensed_now_, state_);
  target_.translation() = state_.position;
  w.gripper().set_target(target_);
  ++steps_done_;
}

void SkillRunController::on_frame(const sensors::TactileFrame& f) {
  if (!running_) return;
  warper_->warp(f.pressure.pressure_kpa, motion_, aligned_);
  tasks::sensed_components(*skill_, aligned_, raw_);
  sensed_now_ += smoothing_ * (raw_ - sensed_now_);
  deviation_ = sensed_now_ - state_.desired_sensation;
  squared_deviation_time_ += deviation_.squaredNorm() * frame_dt_;
  for (int c = 0; c < components(); ++c) {
    sensed_[static_cast<std::size_t>(c)].push(static_cast<float>(sensed_now_[c]));
    desired_[static_cast<std::size_t>(c)].push(static_cast<float>(state_.desired_sensation[c]));
  }
  ++frames_;
}

void SkillRunController::finish(tasks::EpisodeStatus status, std::string message) {
  if (!running_) return;
  running_ = false;  // the hook is removed in update(): not while the session iterates its hooks
  SkillRunResult r;
  r.label = label_;
  r.status = status;
  r.message = std::move(message);
  r.frames = frames_;
  r.reward = -squared_deviation_time_ / duration_s_;
  results_.push_back(r);
}

void SkillRunController::detach() {
  if (generation_ == session_.generation()) {
    if (hook_ != 0) session_.remove_pre_step_hook(hook_);
    if (listener_ != 0) session_.sensor().remove_listener(listener_);
  } else if (hook_ != 0) {
    session_.remove_pre_step_hook(hook_);  // hooks belong to the session, listeners died with the world
  }
  hook_ = listener_ = 0;
}

void SkillRunController::stop() {
  pending_.reset();
  if (running_) {
    running_ = false;
    SkillRunResult r;
    r.label = label_ + " (stopped)";
    r.frames = frames_;
    r.reward = -squared_deviation_time_ / duration_s_;
    r.message = "stopped after " + std::to_string(frames_) + " frames";
    results_.push_back(r);
  }
  detach();
}

void SkillRunController::update() {
  if (pending_) {
    if (session_.loading()) return;
    Pending p = std::move(*pending_);
    pending_.reset();
    if (!session_.load_error().empty()) {
      error_ = session_.load_error();
      return;
    }
    try {
      begin(p);
    } catch (const std::exception& e) {
      error_ = e.what();
    }
    return;
  }
  if (running_ && generation_ != session_.generation()) {  // the world was reset or replaced under the run
    running_ = false;
    error_ = "the scene was reset; the run stopped";
  }
  if (running_ && steps_done_ >= steps_ && check_last_step(session_.world())) finish(tasks::EpisodeStatus::kOk, "");
  if (!running_ && hook_ != 0) detach();
}

}  // namespace tactus::app
