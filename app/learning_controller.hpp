#pragma once
// REPS on a skill's tactile feedback weights, started and stopped from the studio (thesis 3.5):
// learn_feedback runs on a background thread with the chosen scene variant while the UI keeps
// drawing; its progress hooks feed a reward history (mean and standard error over the runs done so
// far, per set), an episode counter and the current policy mean. No GUI code.
#include <Eigen/Core>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "app/background_job.hpp"
#include "engine/tasks/learning.hpp"

namespace tactus::app {

struct LearningSettings {
  std::string scene = "scrape-elevated";  // or scrape-ramp, or a scene file
  int updates = 6;
  int episodes = 10;  // per set (REPS needs >= 2)
  int runs = 3;       // error bars need >= 2
  int threads = 1;    // the UI thread shares the machine
  double initial_sigma = 1.5;
  double epsilon = 0.5;
  std::uint64_t seed = 0;
};

// One point of the reward plot: set k (0 = before learning, k = after k updates).
struct RewardPoint {
  int set = 0;
  double mean = 0.0;            // over the runs that reached this set
  double standard_error = 0.0;  // of those runs' means (0 with one)
  int runs = 0;
};

enum class LearningState { kIdle, kRunning, kStopping, kDone, kCancelled, kFailed };
const char* learning_state_name(LearningState s);

class LearningController {
 public:
  LearningController() = default;
  ~LearningController();

  void set_skill(std::shared_ptr<const tasks::Skill> skill, std::string source);
  void load_skill(const std::string& path);  // throws InputError
  [[nodiscard]] const std::shared_ptr<const tasks::Skill>& skill() const { return skill_; }
  [[nodiscard]] const std::string& skill_source() const { return skill_source_; }

  LearningSettings settings;

  // Starts learn_feedback on its own thread; false when no skill is set or one is running.
  bool start();
  void stop();  // asks it to stop after the episodes in flight
  void poll();  // once per UI frame: collects the result

  [[nodiscard]] LearningState state() const;
  [[nodiscard]] std::vector<RewardPoint> rewards() const;
  [[nodiscard]] long long episodes_done() const;
  [[nodiscard]] long long episodes_total() const;
  [[nodiscard]] int current_run() const;
  [[nodiscard]] Eigen::VectorXd current_weights() const;  // the policy mean being learned (empty before a start)
  [[nodiscard]] const std::optional<tasks::LearnResult>& result() const { return result_; }
  [[nodiscard]] const std::string& error() const { return error_; }
  // The weights to run as "learned": the finished result's mean over runs, else the current policy mean.
  [[nodiscard]] Eigen::VectorXd learned_weights() const;

 private:
  struct Shared {
    mutable std::mutex mutex;
    std::vector<std::vector<double>> run_means;  // per set, per run reached
    long long episodes_done = 0;
    int run = 0;
    Eigen::VectorXd weights;
  };
  std::shared_ptr<const tasks::Skill> skill_;
  std::string skill_source_;
  std::shared_ptr<Shared> shared_ = std::make_shared<Shared>();
  BackgroundJob<tasks::LearnResult> job_;
  LearningState state_ = LearningState::kIdle;
  long long total_ = 0;
  std::optional<tasks::LearnResult> result_;
  std::string error_;
};

// Mean and standard error of the per-run means of each set, as learn_feedback computes them.
std::vector<RewardPoint> reward_points(const std::vector<std::vector<double>>& run_means);

// Weight of (component, phase, motion dimension) in a feedback vector (Skill::feedback_size()).
double feedback_weight(const tasks::Skill& skill, const Eigen::VectorXd& theta, int component, int phase, int motion_dim);

}  // namespace tactus::app
