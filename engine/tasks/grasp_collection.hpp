#pragma once
// Grasp datasets for in-hand localization (thesis 4.2.1): many grasps of one object at random
// reachable in-hand poses with one grip force, each with its tactile frame(s) after settling and the
// true pose of the object's reference frame.
#include <cstdint>
#include <functional>
#include <optional>

#include "algorithms/common/rng.hpp"
#include "engine/io/grasp_dataset.hpp"
#include "engine/tasks/grasp.hpp"
#include "engine/scene/scene_spec.hpp"

namespace tactus::tasks {

struct GraspCollectionOptions {
  int count = 40;
  double grip_force_n = 15.0;
  // Random poses: the object's grip point (its file's [grasp] grip_point_m) within +-offset_cm of
  // the pad centre along x and y, the handle angle uniform in [angle_min_deg, angle_max_deg].
  // Unset: the object file's [grasp] values.
  std::optional<double> offset_cm;
  std::optional<double> angle_min_deg, angle_max_deg;
  int frames = 1;            // consecutive frames recorded after settling
  double settle_s = 0.5;
  int max_attempts = 50;     // per grasp, for poses that would put the object inside the hand
  // Exploratory re-grasp (unset: none): after the grasp's frames, the jaws open, the hand moves
  // by this distance along the handle axis it meant to grasp at (the requested angle, towards the
  // object's +x) and closes again; `frames` more frames are recorded with that commanded motion
  // as their hand_pose and the object's true pose in the new hand plane. In the simulation the
  // re-grasp is a fresh grasp of the object at the pose the commanded motion predicts (the object
  // kept still while the jaws were open), so it settles on its own, as a real re-grasp would.
  // A re-grasp that does not fit in the hand is left out of that grasp's record.
  std::optional<double> regrasp_cm;
  // Frames of every phase of the grasp (io::FramePhase), not only at rest: every sensor frame
  // while the jaws close (the object weightless, as in every grasp here) and while it settles
  // under gravity, then the `frames` rest frames, then every frame while the hand lifts by
  // `lift_mm` over `lift_s` and holds the height for `hold_s`. Closing, settling and lift frames
  // carry the object's true pose at that frame. The physics up to the end of the settling is step
  // for step that of a grasp without phases; the rest frames then follow the sensor's own frame
  // clock (up to one frame period earlier than without phases, the object at rest either way) and
  // their noise differs (the sensor has drawn noise for the earlier frames).
  bool phases = false;
  double lift_mm = 5.0;
  double lift_s = 0.1;
  double hold_s = 0.2;
};

// One grasp at a random reachable pose, drawn from `rng` exactly as collect_grasps draws each of
// its grasps (grasp i of a collection with seed s uses Rng(s).split(i)): the pose within the
// options' (or the object file's) ranges, redrawn while it would put the object inside the hand.
// `index` only names the grasp in the InputError thrown when no attempt fits.
struct RandomGrasp {
  GraspSession session;
  GraspRequest request;  // as asked for; session.outcome.true_pose is where the object settled
  std::uint64_t physics_seed = 0;  // the seed perform_grasp was given
};
RandomGrasp random_grasp(const scene::SceneSpec& base, const scene::ObjectModel& object, const GraspCollectionOptions& options,
                         Rng& rng, int index = 0);

io::GraspDataset collect_grasps(const scene::SceneSpec& base, const scene::ObjectModel& object,
                                const GraspCollectionOptions& options, std::uint64_t seed,
                                const std::function<void(int, int)>& progress = {});

}  // namespace tactus::tasks
