#pragma once
// Learning the tactile feedback weights of a skill with episodic REPS (thesis 3.5, 4.4): each run
// starts from zero feedback with an isotropic Gaussian policy, draws a set of episodes, updates the
// policy from their rewards, and repeats. Episodes are independent worlds evaluated on a pool of
// threads; every episode's seed derives from (seed, run, set, episode), so results are the same
// bytes whatever the number of threads.
//
// Failed episodes (physics diverged, tool lost) are not fed to REPS as they are: each gets the
// worst reward of its set's successful episodes minus one standard deviation of them (at least
// 1), so it carries the least weight without distorting the temperature; a set where every
// episode failed stops the run with an error.
#include <atomic>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "algorithms/common/rng.hpp"
#include "algorithms/learning/gaussian_policy.hpp"
#include "engine/tasks/episode.hpp"

namespace tactus::tasks {

struct LearnState;

struct LearnOptions {
  int updates = 6;           // policy updates; sets of episodes = updates, plus one evaluation set of the final policy
  int episodes = 20;         // per set
  int runs = 3;
  double initial_sigma = 1.5;  // isotropic exploration of the initial policy (weights in motion-force per unit of normalized deviation)
  double epsilon = 0.5;      // REPS KL bound per update
  int threads = 1;
  EpisodeOptions episode;
  // Hooks for interactive front ends (the studio); they change no result. `cancel` is read before
  // every episode: once it is true no new episode starts and learn_feedback throws LearnCancelled.
  const std::atomic<bool>* cancel = nullptr;
  // Called with the policy mean before the first set of every run and after every update.
  std::function<void(int run, int set, const Eigen::VectorXd& policy_mean)> on_policy;
  // Checkpoints (`learn --resume`): continue from `resume` (a state on_checkpoint gave) instead of
  // the start; on_checkpoint is called after every set and every run's baseline with the state to
  // continue from. A resumed learning gives the same bytes as one never interrupted.
  const LearnState* resume = nullptr;
  std::function<void(const LearnState&)> on_checkpoint;
};

struct LearnCancelled : std::runtime_error {
  LearnCancelled() : std::runtime_error("learning cancelled") {}
};

struct SetStats {
  int set = 0;                    // 0: before learning; k: after k updates
  std::vector<double> run_mean;   // mean reward of the set's episodes, per run
  double mean = 0.0;              // over runs
  double standard_error = 0.0;    // of the run means (0 with one run)
  int failed = 0;                 // failed episodes over all runs
  std::vector<double> kl;         // achieved KL of the update that followed, per run (empty for the last set)
};

struct LearnResult {
  std::vector<SetStats> sets;                    // updates + 1 entries
  std::vector<Eigen::VectorXd> final_mean;       // per run: the learned weights (policy mean)
  Eigen::VectorXd final_mean_over_runs;
  Eigen::VectorXd final_standard_error;         // per weight, of the runs' final means (0 with one run)
  double zero_feedback_mean = 0.0;               // baseline: the same episodes' seeds, weights 0
  double zero_feedback_standard_error = 0.0;
  long long episodes_run = 0;
  double simulated_s = 0.0;
  double wall_s = 0.0;
};

// Where a learning stands between two sets: enough to continue it bit for bit.
struct LearnState {
  int run = 0;  // the run in progress
  int set = 0;  // its next set; 0: the run starts afresh; updates + 1: its zero-feedback baseline is next
  Eigen::VectorXd policy_mean;  // the run's policy now (unused when set is 0)
  Eigen::MatrixXd policy_cov;
  Rng::State rng;               // the run's sampling generator now (unused when set is 0)
  LearnResult partial;          // what the finished sets and runs gave; wall_s: time spent so far
  std::vector<double> zero_means;  // baseline mean reward of each finished run
};

using LearnProgress = std::function<void(int run, int set, const SetStats& partial)>;

LearnResult learn_feedback(const Skill& skill, const scene::SceneSpec& scene, const LearnOptions& options,
                           std::uint64_t seed, const LearnProgress& progress = {});

// Evaluates `thetas` (rows) as episodes on `threads` threads; results in row order. With `cancel`
// set to true, no further episode starts and LearnCancelled is thrown once the running ones end.
std::vector<EpisodeResult> run_episodes(const EpisodeRunner& runner, const Eigen::MatrixXd& thetas,
                                        const std::vector<std::uint64_t>& seeds, int threads,
                                        const std::atomic<bool>* cancel = nullptr);

// The rewards REPS sees for a set (failed episodes replaced as described above).
Eigen::VectorXd rewards_for_update(const std::vector<EpisodeResult>& results);

}  // namespace tactus::tasks
