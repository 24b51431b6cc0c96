#pragma once
// Recording demonstrations in the studio: a take is streamed to disk frame by frame while the
// person teaches (the recording format of engine/io/recording.hpp, flushed at least every
// `flush_interval_s`, so a crash or SIGKILL keeps it), then saved as a demonstration or discarded.
// The session's demonstrations can be replayed (tactile frames and hand trajectory on a timeline)
// and a skill built from the selected ones on a background thread, with the same code and files
// as `tactus-headless skill build`. No GUI code.
//
// Files in `dir`: the take being recorded or awaiting save/discard is `take_NN.jsonl`; saving renames
// it to `demo_NN.jsonl` (the name `tactus-headless teach` uses); skills are `skill_NN.json` with the
// CLI's figures `skill_NN_fig3_1.png`, `skill_NN_fig3_2.png` next to them.
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/background_job.hpp"
#include "app/sim_session.hpp"
#include "engine/io/recording.hpp"
#include "engine/tasks/skill.hpp"

namespace tactus::app {

struct RecordingSettings {
  std::filesystem::path dir = "tactus-recordings";
  std::string task = "scrape";   // the header's task (what the demonstrations teach)
  double flush_interval_s = 0.5;  // wall time between forced flushes while recording
  bool figures = true;            // write the skill figures as `skill build` does
};

enum class TakeState { kIdle, kRecording, kStopped };

// The take's timeline: per frame its time and the largest cell pressure and sensed force.
struct Timeline {
  std::vector<float> t_s;
  std::vector<float> max_kpa;
  std::vector<float> force_n;  // true normal force, both pads
  void clear() { t_s.clear(), max_kpa.clear(), force_n.clear(); }
  [[nodiscard]] double duration_s() const { return t_s.empty() ? 0.0 : t_s.back() - t_s.front(); }
};

struct Demonstration {
  std::filesystem::path path;
  int frames = 0;
  double duration_s = 0.0;
  double max_kpa = 0.0;
  std::string completeness = "complete";  // io::completeness() of the file
  bool complete = true;                   // ran to its end (a version 1 file cannot say: true)
  bool selected = true;  // used for the next skill build
};

// A loaded recording played back on its timeline.
struct Replay {
  int demo = -1;  // index into demos()
  io::Recording recording;
  double t_s = 0.0;  // since the first frame
  bool playing = false;
  [[nodiscard]] int frame_index() const;  // the frame shown at t_s
  [[nodiscard]] double duration_s() const;
};

struct SkillBuildOutcome {
  std::filesystem::path path;
  std::shared_ptr<const tasks::Skill> skill;
  int demonstrations = 0;
  int frames = 0;
};

class RecordingController {
 public:
  using Clock = std::function<double()>;  // seconds, monotonic
  RecordingController(SimSession& session, RecordingSettings settings = {}, Clock clock = {});
  ~RecordingController();
  RecordingController(const RecordingController&) = delete;
  RecordingController& operator=(const RecordingController&) = delete;

  // Take. start() throws InputError when the folder cannot be created; stop/save/discard do
  // nothing when there is nothing to stop/save/discard (the panel greys them out).
  void start();
  void stop();
  std::optional<std::filesystem::path> save();  // the demonstration's path
  void discard();
  void toggle() { state_ == TakeState::kRecording ? stop() : start(); }
  [[nodiscard]] TakeState state() const { return state_; }
  [[nodiscard]] const Timeline& timeline() const { return timeline_; }
  [[nodiscard]] const std::filesystem::path& take_path() const { return take_path_; }
  [[nodiscard]] long long take_frames() const { return static_cast<long long>(timeline_.t_s.size()); }
  [[nodiscard]] long long flushes() const { return flushes_; }
  // The last problem with the take's file (a failed write ends the take; "" if none).
  [[nodiscard]] const std::string& error() const { return error_; }

  // The session's demonstrations (saved takes, and recordings added from a folder).
  [[nodiscard]] std::vector<Demonstration>& demos() { return demos_; }
  // Adds every recording (*.jsonl but takes) of `folder` not already listed; returns how many.
  int add_folder(const std::filesystem::path& folder);
  void add_file(const std::filesystem::path& file);  // throws InputError for an unreadable recording

  // Replay.
  void open_replay(int demo);  // throws InputError when the file is unreadable
  void close_replay() { replay_.reset(); }
  [[nodiscard]] Replay* replay() { return replay_ ? &*replay_ : nullptr; }
  [[nodiscard]] const sensors::TactileFrame* replay_frame() const;

  // Skill building from the selected demonstrations, in the background.
  bool build_skill(const tasks::SkillBuildOptions& options);  // false: a build runs or nothing selected
  [[nodiscard]] bool building() const { return build_.running(); }
  [[nodiscard]] const JobProgress* build_progress() const { return build_.progress(); }
  [[nodiscard]] const std::optional<SkillBuildOutcome>& last_skill() const { return last_skill_; }
  [[nodiscard]] const std::string& build_error() const { return build_error_; }

  // Once per UI frame (wall_dt_s: for the replay): follows a replaced world (a running take
  // stops), flushes the take, advances the replay, collects a finished build.
  void update(double wall_dt_s = 0.0);

  [[nodiscard]] const RecordingSettings& settings() const { return settings_; }

 private:
  void attach();
  void on_frame(const sensors::TactileFrame& frame);
  [[nodiscard]] int next_index() const;

  SimSession& session_;
  RecordingSettings settings_;
  Clock clock_;
  long long generation_ = -1;
  int listener_ = 0;
  sensors::TactileSensor* sensor_ = nullptr;
  TakeState state_ = TakeState::kIdle;
  std::unique_ptr<io::RecordingWriter> writer_;
  std::filesystem::path take_path_;
  int take_index_ = -1;
  Timeline timeline_;
  double last_flush_s_ = 0.0;
  long long flushes_ = 0;
  std::vector<Demonstration> demos_;
  std::optional<Replay> replay_;
  BackgroundJob<SkillBuildOutcome> build_;
  std::optional<SkillBuildOutcome> last_skill_;
  std::string build_error_;
  std::string error_;
};

// Builds a skill from recordings exactly as `tactus-headless skill build` does (file names as
// given, the CLI's figures unless `figures` is false) and saves it atomically to `out`.
SkillBuildOutcome build_and_save_skill(const std::vector<std::filesystem::path>& demos, const tasks::SkillBuildOptions& options,
                                       const std::filesystem::path& out, bool figures, JobProgress* progress = nullptr);

}  // namespace tactus::app
