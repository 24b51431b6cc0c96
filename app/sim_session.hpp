#pragma once
// The simulation behind the studio: one scene's World with its tactile sensor, run in real time.
// Each UI frame hands over the wall time that passed; the session steps the fixed-rate physics
// (1 kHz) to keep up, within a per-frame work budget, and reports when it falls behind instead of
// stalling the UI. Loading a scene happens on a background thread (the old scene keeps running
// until the new one is ready). A scene with [robot] gets its arm attached wherever its world is
// built (engine/robot/scene_robot.hpp), so whatever steers the gripper's target in the session's
// world (the drag, a skill run) steers the arm. No GUI code.
#include <cstdint>
#include <functional>
#include <future>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "engine/robot/arm_sim.hpp"
#include "engine/scene/scene_spec.hpp"
#include "engine/sensors/tactile_sensor.hpp"
#include "engine/world/world.hpp"

namespace tactus::app {

struct AdvanceResult {
  int steps = 0;               // physics steps taken this frame
  double work_s = 0.0;         // wall time they took
  bool budget_hit = false;     // stopped early: the frame's work budget was used up
  double dropped_s = 0.0;      // simulated time given up this frame (backlog beyond the cap)
};

struct SessionSettings {
  double frame_budget_s = 0.030;  // physics work per UI frame, at most
  double max_backlog_s = 0.250;   // simulated time allowed to be owed (a scheduling hiccup); beyond it, dropped
};

class SimSession {
 public:
  using Clock = std::function<double()>;  // seconds, monotonic

  // Loads `scene` (a name from assets/scenes or a path) synchronously. Throws InputError.
  explicit SimSession(const std::string& scene, std::uint64_t seed = 0, SessionSettings settings = {},
                      Clock clock = {});
  ~SimSession();

  [[nodiscard]] world::World& world() { return *world_; }
  [[nodiscard]] const world::World& world() const { return *world_; }
  [[nodiscard]] sensors::TactileSensor& sensor() { return *sensor_; }
  // The arm carrying the gripper in scenes with [robot]; nullptr when the gripper floats.
  [[nodiscard]] const robot::ArmSim* arm() const { return arm_.get(); }
  // The Cartesian impedance that moves the hand: the arm's when it carries the gripper (it takes
  // the gripper's over and zeroes the gripper's own), else the gripper's.
  [[nodiscard]] scene::ImpedanceSpec hand_impedance() const;
  [[nodiscard]] const scene::SceneSpec& spec() const { return world_->spec(); }
  [[nodiscard]] const std::string& scene_source() const { return source_; }  // as given to load
  [[nodiscard]] std::uint64_t seed() const { return seed_; }
  // Increases whenever the world is replaced (reset, load): holders of references re-attach.
  [[nodiscard]] long long generation() const { return generation_; }

  // Replaces the world by a fresh one of the same scene and seed (synchronously).
  void reset();
  // Starts building `scene` in the background; poll() swaps it in when ready. Errors (a bad
  // scene file) end up in load_error().
  void request_load(const std::string& scene);
  [[nodiscard]] bool loading() const { return pending_.valid(); }
  [[nodiscard]] const std::string& loading_name() const { return pending_name_; }
  [[nodiscard]] const std::string& load_error() const { return load_error_; }
  void poll();  // called every frame
  void load_now(const std::string& scene);  // synchronous; throws InputError
  // Replaces the world by one built elsewhere (a performed grasp); `label` names it in the UI.
  // It is taken as built: no arm is attached to it (the grasp tasks use the floating gripper).
  void adopt(std::unique_ptr<world::World> world, std::unique_ptr<sensors::TactileSensor> sensor, std::string label);

  [[nodiscard]] bool running() const { return running_; }
  void set_running(bool on);
  [[nodiscard]] double speed() const { return speed_; }
  void set_speed(double factor);  // clamped to 1/16 .. 4

  // Real-time stepping: `wall_dt_s` of wall time has passed since the last call.
  AdvanceResult advance(double wall_dt_s);
  // Steps now, whatever the running state (single step while paused).
  void step(int physics_steps);

  // Called before every physics step, in the order added (the drag controller's compliant target
  // update, a running skill's DMP step). Returns an id for remove_pre_step_hook.
  int add_pre_step_hook(std::function<void(world::World&)> hook);
  void remove_pre_step_hook(int id);

  // Statistics.
  [[nodiscard]] double behind_s() const { return behind_s_; }          // total simulated time dropped
  [[nodiscard]] long long frames_behind() const { return frames_behind_; }  // frames that hit the budget
  [[nodiscard]] double real_time_factor() const { return rtf_; }        // recent sim s per wall s
  [[nodiscard]] const AdvanceResult& last_advance() const { return last_; }
  [[nodiscard]] const SessionSettings& settings() const { return settings_; }

 private:
  struct Built {  // members in the order they must be built; destroyed in reverse
    std::unique_ptr<world::World> world;
    std::unique_ptr<robot::ArmSim> arm;
    std::unique_ptr<sensors::TactileSensor> sensor;
  };
  static Built build(const scene::SceneSpec& spec, std::uint64_t seed);
  void install(Built built, std::string source);
  void one_step();
  void release_world();  // sensor, arm, world: each goes before what it holds on to

  SessionSettings settings_;
  Clock clock_;
  std::uint64_t seed_;
  std::string source_;
  // Declared in build order, so destroyed sensor first, then the arm (it holds the world's
  // bodies and step listener), then the world.
  std::unique_ptr<world::World> world_;
  std::unique_ptr<robot::ArmSim> arm_;
  std::unique_ptr<sensors::TactileSensor> sensor_;
  long long generation_ = 0;
  std::future<Built> pending_;
  std::string pending_name_;
  std::string load_error_;
  bool running_ = true;
  double speed_ = 1.0;
  double owed_s_ = 0.0;
  double behind_s_ = 0.0;
  long long frames_behind_ = 0;
  double rtf_ = 0.0, rtf_sim_ = 0.0, rtf_wall_ = 0.0;
  AdvanceResult last_;
  std::vector<std::pair<int, std::function<void(world::World&)>>> pre_step_;
  int next_hook_ = 1;
};

}  // namespace tactus::app
