#pragma once
// The simulated world of one scene: a fixed-step Bullet world (1 kHz by default) with the table,
// its optional elevation and ramp, the gripper and the objects. One seeded generator makes every
// random choice, so two worlds built from the same scene and seed step through identical states.
#include <Eigen/Geometry>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "algorithms/common/rng.hpp"
#include "engine/gripper/foam_contact.hpp"
#include "engine/gripper/gripper.hpp"
#include "engine/scene/scene_spec.hpp"
#include "engine/world/sim_body.hpp"

class btCollisionDispatcher;
class btBroadphaseInterface;
class btSequentialImpulseConstraintSolver;
class btDiscreteDynamicsWorld;

namespace tactus::world {

struct WorldOptions {
  GripperParams gripper;
  FoamFoundation foam;  // the pads' foundation in scenes with pad_contact = "foundation"
  // An in-hand object is gripped before time 0: the jaws close for `preload_close_s` with the
  // object's gravity off, then it settles under gravity for `preload_settle_s`.
  double preload_close_s = 0.25;
  double preload_settle_s = 0.25;
};

class World {
 public:
  World(const scene::SceneSpec& spec, std::uint64_t seed, const WorldOptions& options = {});
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  void step();
  void step_seconds(double seconds);  // rounds to whole steps

  [[nodiscard]] double dt() const { return dt_; }
  [[nodiscard]] double time_s() const { return static_cast<double>(steps_) * dt_; }
  [[nodiscard]] long long steps() const { return steps_; }
  [[nodiscard]] const scene::SceneSpec& spec() const { return spec_; }
  [[nodiscard]] Rng& rng() { return rng_; }
  [[nodiscard]] Gripper& gripper() { return *gripper_; }
  [[nodiscard]] const Gripper& gripper() const { return *gripper_; }
  [[nodiscard]] btDiscreteDynamicsWorld& dynamics() { return *dynamics_; }
  [[nodiscard]] const std::vector<std::unique_ptr<SimBody>>& bodies() const { return bodies_; }
  [[nodiscard]] SimBody* find(const std::string& name) const;
  // The scene's objects (tools, probes), in file order.
  [[nodiscard]] const std::vector<SimBody*>& objects() const { return objects_; }
  [[nodiscard]] SimBody* held_object() const { return held_; }
  [[nodiscard]] Eigen::Vector3d gravity() const;

  // Height of the highest static surface (table, elevation, ramp) below (x, y), by a ray cast.
  [[nodiscard]] double surface_height_m(double x, double y) const;
  // Pose of an object's reference frame in the hand plane.
  [[nodiscard]] scene::InHandPose in_hand_pose(const SimBody& object) const;
  // Places `object` between the pads at `pose` (jaws opened to fit it) and grips it as the
  // preload does; used by scenes with in_hand objects and by grasp experiments.
  void grip_in_hand(SimBody& object, const scene::InHandPose& pose);

  // A body moved by the program, not by forces (a pusher, a probe): it pushes dynamic bodies and
  // is not pushed back. Move it with set_kinematic_pose before each step; its velocity follows
  // from the poses.
  SimBody& add_kinematic_body(std::string name, std::vector<scene::ObjectPart> parts, const Eigen::Isometry3d& frame_pose,
                              double friction);
  void set_kinematic_pose(SimBody& body, const Eigen::Isometry3d& frame_pose);

  // Positions, orientations and velocities of every dynamic body, for determinism checks.
  [[nodiscard]] std::vector<double> state_vector() const;

  // Called after every physics step (sensors sample here). Returns an id for removal.
  int add_step_listener(std::function<void(World&)> listener);
  void remove_step_listener(int id);

  void reset_clock() { steps_ = 0; }

 private:
  void build_static_scenery();
  SimBody& add_body(std::unique_ptr<SimBody> body);
  void reject_overlap_with_hand(SimBody& object, const scene::InHandPose& pose);

  scene::SceneSpec spec_;
  WorldOptions options_;
  double dt_;
  long long steps_ = 0;
  Rng rng_;
  std::unique_ptr<PadCollisionConfiguration> collision_config_;
  std::unique_ptr<btCollisionDispatcher> dispatcher_;
  std::unique_ptr<btBroadphaseInterface> broadphase_;
  std::unique_ptr<btSequentialImpulseConstraintSolver> solver_;
  std::unique_ptr<btDiscreteDynamicsWorld> dynamics_;
  std::vector<std::unique_ptr<SimBody>> bodies_;
  std::vector<SimBody*> objects_;
  SimBody* held_ = nullptr;
  std::unique_ptr<Gripper> gripper_;
  std::vector<std::pair<int, std::function<void(World&)>>> listeners_;
  int next_listener_id_ = 1;
};

}  // namespace tactus::world
