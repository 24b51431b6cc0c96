#pragma once
// Grasp datasets: tactile frames of many grasps of one object, each with the true in-hand pose of
// the object's reference frame, for building and testing in-hand localization models. The file is
// JSON Lines (docs/localization.md has the full description and an example):
//
//   line 1, the header:
//     {"format": "tactus.grasp-dataset", "version": 1, "object": "hammer", "symmetry_deg": 0,
//      "grip_force_n": 15, "seed": 7 | null, "source": "simulation", "grasp_count": 40,
//      "units": {"position": "cm", "angle": "deg", "pressure": "kPa", "time": "s"},
//      "layout": {"pads": [{"rows": 8, "cols": 8, "cell_centers_cm": [[x, y], ...]}, ...]},
//      "notes": "...", "info": {"NAME": number, ...}}           (notes and info optional)
//   then one line per grasp:
//     {"index": 0, "true_pose": {"x_cm": .., "y_cm": .., "angle_deg": ..} | null,
//      "frames": [{"t": 0.52, "pressure_kpa": [pad 0 rows x cols, pad 1 rows x cols, ...],
//                  "hand_pose": {..}, "true_pose": {..}, "phase": "rest"}, ...],  (the last three optional)
//      "info": {"NAME": number, ...}}                             (info optional)
//
// Cell centres are in the hand plane (x along the pad columns, y along the rows towards the
// fingertips), cell (r, c) of a pad at list index r * cols + c. Readers name FILE:LINE and the
// field of every problem; unknown fields are errors (extra numbers belong in "info").
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "algorithms/tactile/tactile_image.hpp"
#include "engine/scene/scene_spec.hpp"

namespace tactus::io {

inline constexpr const char* kGraspDatasetFormat = "tactus.grasp-dataset";
inline constexpr int kGraspDatasetVersion = 1;

// When in the grasp a frame was taken (file key "phase", optional; absent = rest): while the
// jaws close on the object (closing), while it settles under gravity in the closed grip
// (settling), at rest after settling (rest: the frames of the thesis's protocol), and while the
// hand lifts a few millimetres and holds (lift). `grasps --phases` records all four.
enum class FramePhase { kClosing, kSettling, kRest, kLift };
std::string frame_phase_name(FramePhase p);                 // "closing", "settling", "rest", "lift"
FramePhase frame_phase_from_name(const std::string& name);  // throws InputError naming the choices

struct GraspFrame {
  double t_s = 0.0;        // time stamp of the frame (file key "t")
  TactileImage pressure;   // layout must match the dataset's
  // Exploratory motion (optional, absent in files without it): the pose of this frame's hand
  // plane in the hand plane of the grasp's first frame as the robot commanded it (a re-grasp
  // further along the handle), not as measured; absent = the same hand plane (frames at rest).
  std::optional<scene::InHandPose> hand_pose;
  // The object's true pose in this frame's hand plane when it differs from the grasp's
  // true_pose (which is the pose at the first frame); absent = the grasp's true_pose.
  // Frames of a phase other than rest may carry it without a hand_pose (the object moves while
  // the jaws close, while it settles and when the hand lifts).
  std::optional<scene::InHandPose> true_pose;
  FramePhase phase = FramePhase::kRest;
};

struct GraspRecord {
  int index = 0;                                  // unique within the file
  std::optional<scene::InHandPose> true_pose;     // absent for data without ground truth
  std::vector<GraspFrame> frames;                 // at least one (after settling)
  std::map<std::string, double> info;             // optional extras (opening_m, contact_count, ...)
};

struct GraspDataset {
  std::string object;                             // object name (assets/objects or free text)
  double symmetry_deg = 0.0;                      // 0, or a divisor of 360 (tape: 180)
  std::shared_ptr<const SensorLayout> layout;
  double grip_force_n = 0.0;
  std::optional<std::uint64_t> seed;              // of the collection; none for recorded data
  std::string source = "simulation";              // "simulation", "synthetic", "recorded", ...
  std::string notes;
  std::map<std::string, double> info;
  std::vector<GraspRecord> grasps;
};

// Which image of a grasp's frames the localization uses: the last frame (after settling, the
// default) or the mean of all frames (less noise when several frames were recorded at rest).
// kFuse: every frame votes on its own (see grasp_stages); models are built from each stage's mean.
enum class FrameChoice { kLast, kMean, kFuse };
std::string frame_choice_name(FrameChoice c);                // "last", "mean", "fuse"
FrameChoice frame_choice_from_name(const std::string& name);  // throws InputError naming the choices
// kLast / kMean: the last or mean frame of the frames without a hand_pose (the thesis's grasp;
// exploratory frames are ignored, so the single-frame protocol is the same on files with them).
// kFuse: the mean of the frames without a hand_pose. Only rest frames count when the stage has
// any (closing, settling and lift frames are never the thesis's image).
TactileImage grasp_image(const GraspRecord& grasp, FrameChoice choice);

// Consecutive frames of one hand plane: frames without a hand_pose form the first stage, and
// each run of exploratory frames with one hand_pose forms a further stage (its true pose: that of
// its last frame).
struct GraspStage {
  scene::InHandPose hand_pose;                 // in the first frame's hand plane; zero for the first stage
  std::optional<scene::InHandPose> true_pose;  // the object's pose in this stage's hand plane (last frame's)
  std::vector<int> frames;                     // indices into GraspRecord::frames
};
std::vector<GraspStage> grasp_stages(const GraspRecord& grasp);
// The rest frames of a stage (all of its frames when none is at rest).
std::vector<int> stage_rest_frames(const GraspRecord& grasp, const GraspStage& stage);
// Mean pressure image of the rest frames of a stage (of all its frames when none is at rest).
TactileImage stage_image(const GraspRecord& grasp, const GraspStage& stage);

// Checks a dataset before writing: layout, unique indices, at least one frame per grasp with the
// dataset's cell count, finite numbers, a valid symmetry. Throws InputError naming the grasp.
void validate_grasp_dataset(const GraspDataset& dataset);

std::string format_grasp_dataset(const GraspDataset& dataset);  // validates first
void write_grasp_dataset(const std::filesystem::path& path, const GraspDataset& dataset);  // atomic

// `source` names the text in messages ("FILE:LINE: field ...").
GraspDataset parse_grasp_dataset(const std::string& text, const std::string& source);
GraspDataset read_grasp_dataset(const std::filesystem::path& path);

}  // namespace tactus::io
