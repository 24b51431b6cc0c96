#include "app/learning_controller.hpp"

#include <cmath>

#include "algorithms/common/error.hpp"
#include "engine/io/skill_json.hpp"
#include "engine/scene/scene_spec.hpp"

namespace tactus::app {

const char* learning_state_name(LearningState s) {
  switch (s) {
    case LearningState::kIdle: return "idle";
    case LearningState::kRunning: return "learning";
    case LearningState::kStopping: return "stopping after the episodes in flight";
    case LearningState::kDone: return "done";
    case LearningState::kCancelled: return "stopped";
    case LearningState::kFailed: return "failed";
  }
  return "?";
}

LearningController::~LearningController() { job_.request_cancel(); }

void LearningController::set_skill(std::shared_ptr<const tasks::Skill> skill, std::string source) {
  skill_ = std::move(skill);
  skill_source_ = std::move(source);
}

void LearningController::load_skill(const std::string& path) {
  set_skill(std::make_shared<tasks::Skill>(io::load_skill(path)), path);
}

bool LearningController::start() {
  if (!skill_ || job_.running()) return false;
  const LearningSettings s = settings;
  if (s.updates < 1 || s.episodes < 2 || s.runs < 1) throw InputError("learning: updates >= 1, episodes >= 2 and runs >= 1");
  shared_ = std::make_shared<Shared>();
  result_.reset();
  error_.clear();
  total_ = static_cast<long long>(s.runs) * (s.updates + 2) * s.episodes;  // the sets and each run's zero-feedback baseline
  auto shared = shared_;
  auto skill = skill_;
  job_.start([s, shared, skill](JobProgress& p) {
    tasks::LearnOptions o;
    o.updates = s.updates;
    o.episodes = s.episodes;
    o.runs = s.runs;
    o.threads = s.threads;
    o.initial_sigma = s.initial_sigma;
    o.epsilon = s.epsilon;
    o.cancel = &p.cancel;
    o.on_policy = [shared](int run, int, const Eigen::VectorXd& mean) {
      const std::lock_guard<std::mutex> lock(shared->mutex);
      shared->run = run;
      shared->weights = mean;
    };
    const int episodes = s.episodes;
    const auto scene = scene::load_scene(s.scene);
    return tasks::learn_feedback(*skill, scene, o, s.seed, [shared, episodes](int run, int set, const tasks::SetStats& stats) {
      const std::lock_guard<std::mutex> lock(shared->mutex);
      auto& means = shared->run_means;
      if (means.size() <= static_cast<std::size_t>(set)) means.resize(static_cast<std::size_t>(set) + 1);
      means[static_cast<std::size_t>(set)].push_back(stats.run_mean.back());
      // Each run's zero-feedback baseline follows its last set; count it with that set.
      shared->episodes_done += episodes;
      (void)run;
    });
  });
  state_ = LearningState::kRunning;
  return true;
}

void LearningController::stop() {
  if (!job_.running()) return;
  job_.request_cancel();
  state_ = LearningState::kStopping;
}

void LearningController::poll() {
  if (!job_.finished()) return;
  const bool cancelled = job_.progress() != nullptr && job_.progress()->cancel.load();
  if (auto r = job_.take_result()) {
    result_ = std::move(*r);
    state_ = LearningState::kDone;
    const std::lock_guard<std::mutex> lock(shared_->mutex);
    shared_->episodes_done = result_->episodes_run;
    shared_->weights = result_->final_mean_over_runs;
  } else {
    error_ = job_.error();
    state_ = cancelled ? LearningState::kCancelled : LearningState::kFailed;
  }
}

LearningState LearningController::state() const { return state_; }

std::vector<RewardPoint> LearningController::rewards() const {
  const std::lock_guard<std::mutex> lock(shared_->mutex);
  return reward_points(shared_->run_means);
}

long long LearningController::episodes_done() const {
  const std::lock_guard<std::mutex> lock(shared_->mutex);
  return shared_->episodes_done;
}

long long LearningController::episodes_total() const { return total_; }

int LearningController::current_run() const {
  const std::lock_guard<std::mutex> lock(shared_->mutex);
  return shared_->run;
}

Eigen::VectorXd LearningController::current_weights() const {
  const std::lock_guard<std::mutex> lock(shared_->mutex);
  return shared_->weights;
}

Eigen::VectorXd LearningController::learned_weights() const {
  if (result_) return result_->final_mean_over_runs;
  Eigen::VectorXd w = current_weights();
  if (w.size() == 0 && skill_) w = Eigen::VectorXd::Zero(skill_->feedback_size());
  return w;
}

std::vector<RewardPoint> reward_points(const std::vector<std::vector<double>>& run_means) {
  std::vector<RewardPoint> out;
  for (std::size_t s = 0; s < run_means.size(); ++s) {
    const auto& v = run_means[s];
    if (v.empty()) continue;
    RewardPoint p;
    p.set = static_cast<int>(s);
    p.runs = static_cast<int>(v.size());
    for (double x : v) p.mean += x;
    p.mean /= static_cast<double>(v.size());
    double ss = 0;
    for (double x : v) ss += (x - p.mean) * (x - p.mean);
    p.standard_error = v.size() > 1 ? std::sqrt(ss / static_cast<double>(v.size() - 1) / static_cast<double>(v.size())) : 0.0;
    out.push_back(p);
  }
  return out;
}

double feedback_weight(const tasks::Skill& skill, const Eigen::VectorXd& theta, int component, int phase, int motion_dim) {
  // Order of skill files: index (motion * components + component) * phases + phase.
  const int i = (motion_dim * skill.components() + component) * skill.phase_count() + phase;
  return i >= 0 && i < theta.size() ? theta[i] : 0.0;
}

}  // namespace tactus::app
