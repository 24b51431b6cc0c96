#pragma once
// The closed loop of a scraping skill (thesis 3.2, 4.4) one tactile frame at a time, so that an
// outside agent can act between frames: reset() builds a fresh world and starts the coupled DMPs,
// step() offsets the impedance target by a bounded correction and runs the physics (and the DMPs,
// at the physics rate) until the next tactile frame, 20 ms at the default 1 kHz / 50 Hz.
// EpisodeRunner::run is this loop with zero corrections, so an environment stepped with zeros and
// the CLI's `learn` run one piece of code and give the same numbers.
//
// Per frame k the deviation of the sensed (low-pass filtered, normalized) components y_k from the
// desired y_bar(t_k) adds ||y_k - y_bar(t_k)||^2 dt_frame to a sum S; the episode's reward is
// -S / T (EpisodeRunner), so the step reward -(||y_k - y_bar(t_k)||^2 dt_frame) / T sums to it.
//
// Real-time: step() allocates nothing (reset() does).
#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <string>

#include "algorithms/common/se2.hpp"
#include "algorithms/dmp/coupled_dmp.hpp"
#include "algorithms/tactile/alignment.hpp"
#include "engine/scene/scene_spec.hpp"
#include "engine/robot/arm_sim.hpp"
#include "engine/sensors/tactile_sensor.hpp"
#include "engine/tasks/episode.hpp"
#include "engine/tasks/skill.hpp"
#include "engine/world/world.hpp"

namespace tactus::tasks {

// Throws InputError when `scene` has no object held in the hand or its tactile layout has another
// number of cells than the skill was built for.
void check_skill_fits_scene(const Skill& skill, const scene::SceneSpec& scene);

struct ScrapeStep {
  double reward = 0.0;  // -(||y - y_bar||^2 dt_frame) / T of the frame(s) published in this step
  int frames = 0;       // 0 or 1 (0 only when the episode ended before the next frame)
  bool done = false;    // the episode ended in this step (movement over, diverged, tool lost)
};

class ScrapeControl {
 public:
  // The skill must outlive the controller. Throws as check_skill_fits_scene.
  ScrapeControl(const Skill& skill, scene::SceneSpec scene, EpisodeOptions options = {});
  ~ScrapeControl();
  ScrapeControl(const ScrapeControl&) = delete;
  ScrapeControl& operator=(const ScrapeControl&) = delete;

  // A fresh world of the scene with `seed` (sensor noise), feedback weights theta
  // (Skill::feedback_size() values, else InputError), the first image localized as in
  // EpisodeRunner. Before the first step the latest frame is the sensor's empty one.
  void reset(const Eigen::VectorXd& theta, std::uint64_t seed);

  // Sets the impedance target to the coupled DMP's position plus `correction_m` (world frame,
  // metres; each component clamped to +-max_correction_m) at every physics step until the next
  // tactile frame or the end of the episode. InputError before reset(), after the end, or for a
  // non-finite correction.
  ScrapeStep step(const Eigen::Vector3d& correction_m = Eigen::Vector3d::Zero());

  void set_max_correction_m(double m);  // InputError unless finite and >= 0
  [[nodiscard]] double max_correction_m() const { return max_correction_m_; }

  [[nodiscard]] bool started() const { return world_ != nullptr; }
  [[nodiscard]] bool done() const { return done_; }
  [[nodiscard]] EpisodeStatus status() const { return status_; }
  [[nodiscard]] const std::string& message() const { return message_; }
  [[nodiscard]] int frames() const { return frames_; }
  [[nodiscard]] long long control_steps() const { return steps_done_; }   // physics steps so far
  [[nodiscard]] long long total_control_steps() const { return steps_total_; }
  [[nodiscard]] double duration_s() const { return duration_s_; }         // the skill's T
  [[nodiscard]] double squared_deviation_time() const { return squared_deviation_time_; }
  [[nodiscard]] double reward() const { return -squared_deviation_time_ / duration_s_; }  // so far

  [[nodiscard]] const sensors::TactileFrame& frame() const { return sensor_->latest(); }
  [[nodiscard]] const Eigen::VectorXd& sensed() const { return sensed_; }    // filtered, normalized
  [[nodiscard]] const Eigen::VectorXd& desired() const { return state_.desired_sensation; }
  [[nodiscard]] const Eigen::VectorXd& dmp_position_m() const { return state_.position; }
  [[nodiscard]] double phase_z() const { return state_.z; }  // canonical phase, 1 -> 0
  // The action phase whose kernel is the most active at the current phase (0 .. phases - 1), or
  // Skill::phase_count() where that kernel belongs to no phase.
  [[nodiscard]] int action_phase() const;
  [[nodiscard]] Eigen::Isometry3d hand_pose() const { return world_->gripper().hand_pose(); }
  [[nodiscard]] Eigen::Isometry3d target() const { return world_->gripper().target(); }

  [[nodiscard]] const Skill& skill() const { return skill_; }
  [[nodiscard]] const scene::SceneSpec& scene() const { return scene_; }
  [[nodiscard]] const EpisodeOptions& options() const { return options_; }
  [[nodiscard]] world::World& world() { return *world_; }
  [[nodiscard]] const world::World& world() const { return *world_; }
  [[nodiscard]] sensors::TactileSensor& sensor() { return *sensor_; }
  // The arm carrying the gripper in scenes with [robot]; nullptr for the floating gripper.
  [[nodiscard]] const robot::ArmSim* arm() const { return arm_.get(); }

 private:
  void on_frame(const sensors::TactileFrame& f);
  bool check_health();  // false: the episode failed (status and message set)

  const Skill& skill_;
  scene::SceneSpec scene_;
  EpisodeOptions options_;
  double max_correction_m_ = 0.02;
  std::unique_ptr<world::World> world_;
  std::unique_ptr<robot::ArmSim> arm_;  // scenes with [robot]; declared after world_: destroyed before it
  std::unique_ptr<sensors::TactileSensor> sensor_;
  std::unique_ptr<ImageWarper> warper_;
  std::unique_ptr<dmp::CoupledDmp> coupled_;
  dmp::CoupledDmpState state_;
  Se2 motion_;
  const world::SimBody* tool_ = nullptr;
  Eigen::Vector3d tool_in_hand_start_ = Eigen::Vector3d::Zero();
  Eigen::Isometry3d target_ = Eigen::Isometry3d::Identity();
  Eigen::VectorXd aligned_, sensed_, raw_, deviation_;
  double smoothing_ = 1.0, frame_dt_ = 0.02, duration_s_ = 1.0, squared_deviation_time_ = 0.0;
  double frame_reward_ = 0.0;
  long long steps_total_ = 0, steps_done_ = 0;
  int frames_ = 0;
  bool done_ = false;
  EpisodeStatus status_ = EpisodeStatus::kOk;
  std::string message_;
};

}  // namespace tactus::tasks
