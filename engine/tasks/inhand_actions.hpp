#pragma once
// In-hand actions (thesis 4.3): the gripper holds a tool by its handle and an external pusher moves
// the tool through the grip while the jaws keep closing with the grip force.
//
//   push  the pusher presses on the handle's end (the butt, the object's lowest x) and drives the
//         tool along its axis towards the blade: the handle slides from the -axis side of the
//         hand to the +axis side.
//   pull  the opposite motion, done by pushing from the other side: the pusher presses on the
//         tool's far end (the blade tip, the object's highest x) and drives it back, so the handle
//         slides from the +axis side to the -axis side.
//
// Each action draws its variations from a seeded generator: the handle angle in the hand plane,
// where the grip point sits across and along the axis at the start, the push direction (off the
// axis by a few degrees, so the handle also turns a little), the distance and the speed. Every
// action is one world (grip, then the action) and one recording streamed to disk (task "push" or
// "pull"), so actions can run on any number of threads with the same bytes.
//
// The pusher is a kinematic box (World::add_kinematic_body) 1.4 cm high along the closing axis,
// so it fits between the pads; it collides with the held tool only (a pair filter), never with
// the jaws or the palm, as a finger reaching between the jaws would. While the action runs the
// arm holds the hand with a stiff impedance (ActionProtocol::hold_impedance), as a robot in
// position control does, so the hand does not follow the pusher.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "algorithms/common/rng.hpp"
#include "engine/scene/scene_spec.hpp"

namespace tactus::tasks {

enum class InHandAction { kPush, kPull };
std::string action_name(InHandAction a);                   // "push", "pull"
InHandAction action_from_name(const std::string& name);    // InputError naming the choices

// The ranges each action's variations are drawn from (uniform), and the fixed parts of the script.
// Positions refer to the object's grip point (its file's [grasp] grip_point_m), angles to the
// object's x axis in the hand plane.
struct ActionProtocol {
  double angle_min_deg = -30.0, angle_max_deg = 30.0;  // handle angle in the hand plane
  double lateral_cm = 1.5;            // grip point across the axis from the pad centre, +-
  // Grip point along the axis at the start: push starts with it this far on the -axis side of
  // the pad centre, pull this far on the +axis side.
  double start_min_cm = 2.0, start_max_cm = 3.0;
  double distance_min_cm = 4.0, distance_max_cm = 6.0;  // pusher travel after contact
  double speed_min_cm_s = 2.0, speed_max_cm_s = 6.0;    // pusher speed
  double direction_jitter_deg = 8.0;  // push direction off the tool axis, +-
  double hold_before_s = 0.3;         // at rest before the pusher moves (the first images)
  double hold_after_s = 0.4;          // at rest after it stops
  double approach_gap_cm = 0.4;       // pusher starts this far from the tool's end
  double grip_force_n = 15.0;
  double settle_s = 0.5;              // after closing, under gravity (as grasp datasets)
  scene::ImpedanceSpec hold_impedance{20000.0, 300.0, 300.0, 3.0};
  // Pusher box: along the push direction, across it in the hand plane, along the closing axis.
  double pusher_length_cm = 1.0, pusher_width_cm = 2.4, pusher_height_cm = 1.4;
  double pusher_friction = 0.8;
  // An action is redrawn (up to 20 times) when the tool settles farther than this from its start
  // pose after gripping, or moves less than this fraction of the pusher's travel, or leaves the grip.
  double max_settle_move_cm = 1.0, max_settle_turn_deg = 5.0;
  double min_travel_fraction = 0.5;
};

// One action's drawn variations.
struct ActionParams {
  InHandAction action = InHandAction::kPush;
  scene::InHandPose start_pose;   // requested in-hand pose of the object's frame before gripping
  double push_direction_deg = 0;  // direction the pusher moves, hand plane
  double distance_m = 0;          // pusher travel after contact
  double speed_mps = 0;
};

// Draws one action's variations (the order of draws is part of the format: same seed, same action).
ActionParams draw_action(InHandAction action, const scene::ObjectModel& object, const ActionProtocol& protocol,
                         Rng& rng);

struct ActionSummary {
  ActionParams params;
  std::filesystem::path file;
  std::uint64_t seed = 0;        // of the action's world
  int frames = 0;
  double duration_s = 0;
  scene::InHandPose first_pose, last_pose;  // the simulator's true in-hand pose, first and last frame
  double travel_cm = 0;          // grip point's displacement in the hand along the push direction
  double turn_deg = 0;           // change of the handle angle
  double max_image_change_kpa = 0;  // largest |image - first image| of any cell and frame
};

// Grips `object` in `base` (its gripper, table and [tactile] settings; by default the "grasp"
// scene), performs the action and streams it to `path`. InputError if the start pose does not fit
// in the hand, the tool settles away from it, leaves the grip or moves too little (the protocol's
// limits); the recording is left behind then, to be overwritten or removed by the caller.
ActionSummary record_inhand_action(const scene::SceneSpec& base, const scene::ObjectModel& object,
                                   const ActionParams& params, const ActionProtocol& protocol, std::uint64_t seed,
                                   const std::filesystem::path& path);

struct ActionSetOptions {
  int count = 30;    // per action
  ActionProtocol protocol;
  int threads = 1;
};

// `count` pushes then `count` pulls into DIR/push_NN.jsonl and DIR/pull_NN.jsonl; action k of each
// kind draws from Rng(seed).split(kind * 100003 + k). Results in that order (pushes first).
// `progress(done, total)` is called from the worker threads, one call at a time.
std::vector<ActionSummary> record_inhand_actions(const scene::SceneSpec& base, const scene::ObjectModel& object,
                                                 const ActionSetOptions& options, std::uint64_t seed,
                                                 const std::filesystem::path& dir,
                                                 const std::function<void(int, int)>& progress = {});

// File name of action k: "push_07.jsonl" (two digits at least).
std::string action_file_name(InHandAction action, int k);

}  // namespace tactus::tasks
