#include "app/sim_session.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "algorithms/common/error.hpp"
#include "engine/robot/scene_robot.hpp"

namespace tactus::app {

namespace {
double steady_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
}  // namespace

SimSession::SimSession(const std::string& scene, std::uint64_t seed, SessionSettings settings, Clock clock)
    : settings_(settings), clock_(clock ? std::move(clock) : Clock(steady_seconds)), seed_(seed) {
  load_now(scene);
}

SimSession::~SimSession() {
  if (pending_.valid()) pending_.wait();
  release_world();
}

void SimSession::release_world() {
  sensor_.reset();
  arm_.reset();
  world_.reset();
}

SimSession::Built SimSession::build(const scene::SceneSpec& spec, std::uint64_t seed) {
  Built b;
  b.world = std::make_unique<world::World>(spec, seed);
  // The arm before the sensor, as the headless commands attach them: its controller then runs
  // before the sensor samples in each step's listeners. Building it here runs its inverse
  // kinematics and URDF loading on the loader's thread too; the new world is nobody else's yet.
  b.arm = robot::attach_scene_robot(*b.world);
  // The scene's sensor parameters, as the engine's tasks (episodes, demonstrations) build them.
  b.sensor = std::make_unique<sensors::TactileSensor>(*b.world, spec.tactile);
  return b;
}

void SimSession::install(Built built, std::string source) {
  release_world();
  world_ = std::move(built.world);
  arm_ = std::move(built.arm);
  sensor_ = std::move(built.sensor);
  source_ = std::move(source);
  owed_s_ = 0.0;
  ++generation_;
}

scene::ImpedanceSpec SimSession::hand_impedance() const {
  return arm_ ? arm_->impedance() : world_->gripper().impedance();
}

void SimSession::load_now(const std::string& scene) {
  const scene::SceneSpec spec = scene::load_scene(scene);
  install(build(spec, seed_), scene);
  load_error_.clear();
}

void SimSession::adopt(std::unique_ptr<world::World> world, std::unique_ptr<sensors::TactileSensor> sensor, std::string label) {
  Built b;
  b.world = std::move(world);
  b.sensor = std::move(sensor);
  install(std::move(b), std::move(label));
}

void SimSession::reset() { install(build(world_->spec(), seed_), source_); }

void SimSession::request_load(const std::string& scene) {
  if (pending_.valid()) return;  // one load at a time
  pending_name_ = scene;
  load_error_.clear();
  const std::uint64_t seed = seed_;
  pending_ = std::async(std::launch::async, [scene, seed] { return build(scene::load_scene(scene), seed); });
}

void SimSession::poll() {
  if (!pending_.valid()) return;
  if (pending_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return;
  try {
    install(pending_.get(), pending_name_);
  } catch (const std::exception& e) {
    load_error_ = e.what();
  }
  pending_ = {};
}

void SimSession::set_running(bool on) {
  running_ = on;
  owed_s_ = 0.0;
}

void SimSession::set_speed(double factor) {
  speed_ = std::clamp(std::isfinite(factor) ? factor : 1.0, 1.0 / 16.0, 4.0);
}

void SimSession::one_step() {
  for (auto& [id, hook] : pre_step_) hook(*world_);
  world_->step();
}

int SimSession::add_pre_step_hook(std::function<void(world::World&)> hook) {
  pre_step_.emplace_back(next_hook_, std::move(hook));
  return next_hook_++;
}

void SimSession::remove_pre_step_hook(int id) {
  std::erase_if(pre_step_, [id](const auto& h) { return h.first == id; });
}

void SimSession::step(int physics_steps) {
  for (int i = 0; i < physics_steps; ++i) one_step();
}

AdvanceResult SimSession::advance(double wall_dt_s) {
  AdvanceResult r;
  wall_dt_s = std::clamp(std::isfinite(wall_dt_s) ? wall_dt_s : 0.0, 0.0, 1.0);
  if (!running_) {
    last_ = r;
    return r;
  }
  const double dt = world_->dt();
  owed_s_ += wall_dt_s * speed_;
  if (owed_s_ > settings_.max_backlog_s) {  // we cannot catch up with this: give the time up
    r.dropped_s = owed_s_ - settings_.max_backlog_s;
    owed_s_ = settings_.max_backlog_s;
  }
  const double start = clock_();
  const double due = dt * (1.0 - 1e-6);  // a step is due once (almost) a whole dt is owed: no lost steps to rounding
  while (owed_s_ >= due) {
    one_step();
    owed_s_ -= dt;
    ++r.steps;
    if (clock_() - start > settings_.frame_budget_s) {
      r.budget_hit = owed_s_ >= due;
      break;
    }
  }
  r.work_s = clock_() - start;
  behind_s_ += r.dropped_s;
  if (r.budget_hit || r.dropped_s > 0) ++frames_behind_;
  // Real-time factor over roughly the last second.
  rtf_sim_ += r.steps * dt;
  rtf_wall_ += wall_dt_s;
  if (rtf_wall_ >= 1.0) {
    rtf_ = rtf_sim_ / rtf_wall_;
    rtf_sim_ = rtf_wall_ = 0.0;
  }
  last_ = r;
  return r;
}

}  // namespace tactus::app
