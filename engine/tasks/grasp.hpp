#pragma once
// One grasp: the object is put between the open jaws at a chosen in-hand pose, the jaws close with
// the set force, and the object settles under gravity; the result is its true pose afterwards.
#include <cstdint>
#include <string>

#include "engine/robot/arm_sim.hpp"
#include "engine/scene/scene_spec.hpp"
#include "engine/sensors/tactile_sensor.hpp"
#include "engine/world/world.hpp"

namespace tactus::tasks {

struct GraspRequest {
  scene::ObjectModel object;
  scene::InHandPose pose;        // where the object's frame is put before closing
  double grip_force_n = 15.0;
  double settle_s = 0.5;         // after closing, under gravity
};

struct GraspOutcome {
  scene::InHandPose true_pose;   // after settling
  double opening_m = 0.0;
  double grip_force_n = 0.0;
  int contact_count = 0;         // contact points between the object and the pads
};


// A performed grasp: its world (left in the settled state), the sensor attached to it, the
// outcome and the first full tactile frame read after settling.
struct GraspSession {
  std::unique_ptr<world::World> world;
  std::unique_ptr<robot::ArmSim> arm;  // scenes with [robot]: attached after the grip; destroyed before world
  std::unique_ptr<sensors::TactileSensor> sensor;
  GraspOutcome outcome;
  sensors::TactileFrame frame;
};

// `base` with the request's object alone, at its in-hand pose, and its grip force: the scene
// every grasp of a request is simulated in.
scene::SceneSpec grasp_scene(const scene::SceneSpec& base, const GraspRequest& request);
// Performs the grasp in `base` (its objects replaced by the requested one; its gripper, a URDF
// gripper's shape included, table, [tactile] settings and arm kept), by default the "grasp" scene.
// A scene's arm takes the hand over once the object is gripped (the grip itself is the hand's).
GraspSession perform_grasp(const GraspRequest& request, std::uint64_t seed);
GraspSession perform_grasp(const scene::SceneSpec& base, const GraspRequest& request, std::uint64_t seed);

// Contact points (penetrating or touching) between two bodies in the current step.
int contact_points_between(world::World& world, const world::SimBody& a, const world::SimBody& b);
// The object's contact points with both pads (jaws) together.
int pad_contact_points(world::World& world, const world::SimBody& object);
// What a grasp reports of the world as it is now: the held object's in-hand pose, the opening,
// the grip force and the object's contact points with both pads.
GraspOutcome grasp_outcome(world::World& world, const world::SimBody& object);

}  // namespace tactus::tasks
