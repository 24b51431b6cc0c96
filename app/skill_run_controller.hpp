#pragma once
// Running a skill in the studio's own world, so the person watches it in the viewport: the closed
// loop of tasks::EpisodeRunner (align the first image by the true in-hand pose, project every
// frame on the skill's components, low-pass them, let the coupled DMPs correct the impedance
// target), stepped by the real-time session one physics step at a time. It starts from a fresh
// world of the chosen scene with the session's seed, so its reward equals
// EpisodeRunner::run(theta, seed) for the same weights. The desired and sensed component
// trajectories are kept as scrolling series for the live plot. No GUI code.
#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "algorithms/common/se2.hpp"
#include "algorithms/dmp/coupled_dmp.hpp"
#include "algorithms/tactile/alignment.hpp"
#include "app/sim_session.hpp"
#include "app/tactile_monitor.hpp"
#include "engine/tasks/episode.hpp"

namespace tactus::app {

struct SkillRunResult {
  std::string label;  // "learned", "zero feedback", ...
  double reward = 0.0;
  tasks::EpisodeStatus status = tasks::EpisodeStatus::kOk;
  std::string message;
  int frames = 0;
};

class SkillRunController {
 public:
  explicit SkillRunController(SimSession& session, int history = 600);
  ~SkillRunController();
  SkillRunController(const SkillRunController&) = delete;
  SkillRunController& operator=(const SkillRunController&) = delete;

  // Starts `skill` with feedback weights `theta` in a fresh world of `scene` (a name or path; ""
  // = the session's scene). A different scene is loaded in the background first. Throws
  // InputError for weights of the wrong size or a scene without the skill's tool.
  void start(std::shared_ptr<const tasks::Skill> skill, const Eigen::VectorXd& theta, std::string label,
             const std::string& scene = "", tasks::EpisodeOptions options = {});
  void stop();    // the hand stays where it is
  void update();  // once per UI frame: a loaded scene starts the pending run; a finished run is collected

  [[nodiscard]] bool active() const { return pending_ || running_; }
  [[nodiscard]] bool running() const { return running_; }
  [[nodiscard]] bool waiting_for_scene() const { return pending_.has_value(); }
  [[nodiscard]] double progress() const;  // 0 .. 1 of the run's steps
  [[nodiscard]] const std::string& label() const { return label_; }
  [[nodiscard]] int components() const { return static_cast<int>(sensed_.size()); }
  // Live series: component c's sensed (filtered, normalized) and desired values per frame.
  [[nodiscard]] const std::vector<Series>& sensed() const { return sensed_; }
  [[nodiscard]] const std::vector<Series>& desired() const { return desired_; }
  [[nodiscard]] const std::vector<SkillRunResult>& results() const { return results_; }
  [[nodiscard]] const std::string& error() const { return error_; }

 private:
  struct Pending {
    std::shared_ptr<const tasks::Skill> skill;
    Eigen::VectorXd theta;
    std::string label, scene;
    tasks::EpisodeOptions options;
  };
  void begin(const Pending& p);
  void pre_step(world::World& w);
  bool check_last_step(const world::World& w);  // false: the run ended (diverged, tool lost)
  void on_frame(const sensors::TactileFrame& f);
  void finish(tasks::EpisodeStatus status, std::string message);
  void detach();

  SimSession& session_;
  int history_;
  std::optional<Pending> pending_;
  bool running_ = false;
  long long generation_ = -1;
  int hook_ = 0, listener_ = 0;
  std::shared_ptr<const tasks::Skill> skill_;
  std::string label_;
  tasks::EpisodeOptions options_;
  std::unique_ptr<dmp::CoupledDmp> coupled_;
  dmp::CoupledDmpState state_;
  std::unique_ptr<ImageWarper> warper_;
  Se2 motion_;
  Eigen::Vector3d tool_in_hand_start_ = Eigen::Vector3d::Zero();
  Eigen::Isometry3d target_ = Eigen::Isometry3d::Identity();
  Eigen::VectorXd aligned_, sensed_now_, raw_, deviation_;
  double smoothing_ = 1.0, frame_dt_ = 0.02, duration_s_ = 0.0, squared_deviation_time_ = 0.0;
  long long steps_ = 0, steps_done_ = 0;
  int frames_ = 0;
  std::vector<Series> sensed_, desired_;
  std::vector<SkillRunResult> results_;
  std::string error_;
};

}  // namespace tactus::app
