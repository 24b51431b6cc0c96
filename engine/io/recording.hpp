#pragma once
// Recordings of demonstrations and runs: JSON Lines, streamed to disk while they are made, so a
// crash or kill keeps every frame up to the last flush (at most a fraction of a second). Readable
// without Tactus (Python: one json.loads per line). See docs/recordings.md.
//
//   line 1: {"format": "tactus.recording", "version": 1, "task": "scrape", "scene": "scrape",
//            "source": "scripted" | "person" | ..., "object": "spatula", "seed": 3 | null,
//            "physics_rate_hz": 1000, "sensor_rate_hz": 50,
//            "units": {...}, "layout": {"pads": [{"rows", "cols", "cell_centers_cm"}, ...]},
//            "info": {"NAME": number, ...}}
//   then one line per tactile frame:
//           {"t": s, "hand": {"position_m": [x,y,z], "quaternion_xyzw": [..]}, "target": {...},
//            "object_in_hand": {"x_cm", "y_cm", "angle_deg"} | null, "opening_m": m,
//            "accel_g": [[x,y,z], [x,y,z]], "normal_force_n": [f0, f1],
//            "pressure_kpa": [pad 0 rows x cols, pad 1 ...], "adc": [...],
//            only for sensors with shear channels (docs/sensors.md):
//            "shear_x_n": [...], "shear_y_n": [...] (same shape), "friction_force_n": [[x, y], [x, y]],
//            only in scenes with a robot arm: "joint_q_rad": [q1, ...] (the header's joints' order)}
//   the header of a scene with a robot arm also has "robot": {"urdf": NAME, "joints": [NAME, ...]}
//   last line (version 2 on): {"end": {"frames": N, "duration_s": S, "reason": "finished" | "stopped" | "error: ..."}}
// A last line cut short by a kill is ignored by the reader (and reported as `truncated`). Without
// the closing line a version 2 recording was killed (or lost its end); version 1 files never had one.
#include <Eigen/Geometry>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "engine/scene/scene_spec.hpp"
#include "engine/sensors/tactile_frame.hpp"

namespace tactus::io {

inline constexpr const char* kRecordingFormat = "tactus.recording";
inline constexpr int kRecordingVersion = 2;  // 2: the closing line
inline constexpr int kRecordingOldestVersion = 1;

struct RecordingHeader {
  std::string task;    // "scrape", "push", "pull", "free", ...
  std::string scene;
  std::string source = "scripted";
  std::string object;
  std::optional<std::uint64_t> seed;
  double physics_rate_hz = 1000.0;
  double sensor_rate_hz = 50.0;
  std::shared_ptr<const SensorLayout> layout;
  std::map<std::string, double> info;
  // The arm carrying the gripper (scenes with [robot]); empty for the floating gripper.
  std::string robot_urdf;
  std::vector<std::string> joint_names;  // the arm's movable joints, in the order of joint_q_rad
};

struct RecordedFrame {
  sensors::TactileFrame sensors;
  Eigen::Isometry3d hand = Eigen::Isometry3d::Identity();    // measured end-effector pose
  Eigen::Isometry3d target = Eigen::Isometry3d::Identity();  // commanded impedance target
  std::optional<scene::InHandPose> object_in_hand;            // simulator's ground truth
  Eigen::VectorXd joint_q_rad;  // the arm's joint angles (header's joint_names); empty without an arm
};

// Why a recording ended, as its closing line says. `reason` is "finished" (the script or action
// ran to its end), "stopped" (a person ended the take) or "error: WHAT" (the writer gave up).
struct RecordingEnd {
  long long frames = 0;
  double duration_s = 0.0;  // last frame's time minus the start (info.start_time_s, else 0)
  std::string reason;
};

struct Recording {
  RecordingHeader header;
  int version = kRecordingVersion;
  std::vector<RecordedFrame> frames;
  bool truncated = false;           // the file ended inside a line (killed while writing)
  std::optional<RecordingEnd> end;  // the closing line; absent when killed, or in a version 1 file
};

// The recording's clock at its start: the header's info.start_time_s (the studio's takes start at
// the simulation's time), else 0.
double recording_start_s(const RecordingHeader& header);
// Last frame's time minus the start; 0 for a recording without frames.
double recorded_duration_s(const Recording& recording);

// True when the closing line says the recording ran to its end ("finished" or "stopped").
bool is_complete(const Recording& recording);
// What a user is told: "complete"; "incomplete: killed after N frames, S s" (no closing line);
// "incomplete: error: WHAT after N frames, S s" (the writer failed); or, for version 1 files,
// "no closing line: completeness unknown". S has two decimals.
std::string completeness(const Recording& recording);

// Streams a recording. The header is on disk when the constructor returns; frames are written
// through to the kernel at least every `flush_interval` of wall time (and on close), so killing
// the process loses at most that much.
class RecordingWriter {
 public:
  RecordingWriter(const std::filesystem::path& path, const RecordingHeader& header,
                  std::chrono::milliseconds flush_interval = std::chrono::milliseconds(250));
  ~RecordingWriter();
  RecordingWriter(const RecordingWriter&) = delete;
  RecordingWriter& operator=(const RecordingWriter&) = delete;

  void append(const RecordedFrame& frame);
  void flush();
  // Writes the closing line with `reason` ("finished", "stopped", "error: ..."), flushes and
  // fsyncs; further appends are errors. The destructor of a writer still open closes it with
  // "error: ..." (an exception unwound past it), so only a kill leaves no closing line.
  void close(const std::string& reason = "finished");
  // Closes with reason "error: WHAT" without throwing. After a failed write nothing more is
  // written (the file may end inside a line): it keeps no closing line and reads as killed.
  void abandon(const std::string& what) noexcept;
  [[nodiscard]] long long frames_written() const { return frames_; }
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }

 private:
  void write_all(const std::string& bytes);

  std::filesystem::path path_;
  int fd_ = -1;
  std::shared_ptr<const SensorLayout> layout_;
  std::string buffer_;
  std::chrono::steady_clock::time_point last_flush_;
  std::chrono::milliseconds flush_interval_;
  long long frames_ = 0;
  double start_s_ = 0.0;
  double last_t_s_ = 0.0;
  bool broken_ = false;  // a write failed
};

std::string format_recording_frame(const SensorLayout& layout, const RecordedFrame& frame);
Recording parse_recording(const std::string& text, const std::string& source);
Recording read_recording(const std::filesystem::path& path);

// The recordings (*.jsonl) of a folder, sorted by name; InputError if there are none.
std::vector<std::filesystem::path> recording_files(const std::filesystem::path& dir);

}  // namespace tactus::io
