#include "engine/tasks/learning.hpp"

#include <atomic>
#include <chrono>
#include <cmath>
#include <thread>

#include "algorithms/common/error.hpp"
#include "algorithms/common/rng.hpp"
#include "algorithms/learning/reps.hpp"
#include "engine/io/csv.hpp"

namespace tactus::tasks {

std::vector<EpisodeResult> run_episodes(const EpisodeRunner& runner, const Eigen::MatrixXd& thetas,
                                        const std::vector<std::uint64_t>& seeds, int threads,
                                        const std::atomic<bool>* cancel) {
  const auto n = static_cast<std::size_t>(thetas.rows());
  std::vector<EpisodeResult> results(n);
  std::atomic<std::size_t> next{0};
  auto worker = [&]() {
    for (std::size_t i = next++; i < n; i = next++) {
      if (cancel != nullptr && cancel->load()) return;
      results[i] = runner.run(thetas.row(static_cast<Eigen::Index>(i)).transpose(), seeds[i]);
    }
  };
  const int t = std::max(1, std::min<int>(threads, static_cast<int>(n)));
  std::vector<std::thread> pool;
  for (int k = 1; k < t; ++k) pool.emplace_back(worker);
  worker();
  for (auto& th : pool) th.join();
  if (cancel != nullptr && cancel->load()) throw LearnCancelled();
  return results;
}

Eigen::VectorXd rewards_for_update(const std::vector<EpisodeResult>& results) {
  double worst = std::numeric_limits<double>::infinity();
  double sum = 0, sum2 = 0;
  int ok = 0;
  for (const auto& r : results) {
    if (r.status != EpisodeStatus::kOk) continue;
    worst = std::min(worst, r.reward);
    sum += r.reward;
    sum2 += r.reward * r.reward;
    ++ok;
  }
  if (ok == 0) throw std::runtime_error("every episode of the set failed (" + results.front().message + ")");
  const double mean = sum / ok;
  const double sd = ok > 1 ? std::sqrt(std::max(0.0, (sum2 - ok * mean * mean) / (ok - 1))) : 0.0;
  const double penalty = worst - std::max(1.0, sd);
  Eigen::VectorXd out(static_cast<Eigen::Index>(results.size()));
  for (std::size_t i = 0; i < results.size(); ++i) {
    out[static_cast<Eigen::Index>(i)] = results[i].status == EpisodeStatus::kOk ? results[i].reward : penalty;
  }
  return out;
}

namespace {

std::uint64_t episode_seed(std::uint64_t seed, int run, int set, int episode) {
  const Rng base(seed);
  return base.split(static_cast<std::uint64_t>(run) * 1000003ULL + static_cast<std::uint64_t>(set) * 1009ULL +
                    static_cast<std::uint64_t>(episode))
             .next_u64() >>
         1;
}

void mean_and_error(const std::vector<double>& v, double& mean, double& se) {
  mean = 0;
  for (double x : v) mean += x;
  mean /= static_cast<double>(v.size());
  double ss = 0;
  for (double x : v) ss += (x - mean) * (x - mean);
  se = v.size() > 1 ? std::sqrt(ss / static_cast<double>(v.size() - 1) / static_cast<double>(v.size())) : 0.0;
}

// A set without one successful episode leaves REPS nothing to rank. That follows from what the
// user chose (skill, scene, exploration), so it is reported as such, with what to change.
Eigen::VectorXd set_rewards(const std::vector<EpisodeResult>& results, const std::string& which,
                            const std::string& advice) {
  try {
    return rewards_for_update(results);
  } catch (const std::runtime_error& e) {
    throw InputError("learn: " + which + ": " + e.what() + "; " + advice);
  }
}

std::string exploration_advice(const LearnOptions& o) {
  return "with exploration sigma " + io::format_number(o.initial_sigma) +
         " no episode of this skill in this scene ends well: try a smaller --sigma, or a skill built from more or "
         "gentler demonstrations";
}

const char* const kBaselineAdvice =
    "the skill fails in this scene even without feedback: build it from more or gentler demonstrations";

}  // namespace

LearnResult learn_feedback(const Skill& skill, const scene::SceneSpec& scene, const LearnOptions& o, std::uint64_t seed,
                           const LearnProgress& progress) {
  if (o.updates < 1 || o.episodes < 2 || o.runs < 1) throw InputError("learn: updates >= 1, episodes >= 2 and runs >= 1 are needed");
  const auto t0 = std::chrono::steady_clock::now();
  const EpisodeRunner runner(skill, scene, o.episode);
  const int n = skill.feedback_size();
  LearnResult result;
  std::vector<double> zero_means;
  int first_run = 0, first_set = 0;
  if (o.resume != nullptr) {
    const LearnState& st = *o.resume;
    if (st.run < 0 || st.run > o.runs || st.set < 0 || st.set > o.updates + 1 ||
        st.partial.sets.size() != static_cast<std::size_t>(o.updates + 1) ||
        st.partial.final_mean.size() != static_cast<std::size_t>(st.run) || st.zero_means.size() != static_cast<std::size_t>(st.run) ||
        (st.set > 0 && (st.policy_mean.size() != n || st.policy_cov.rows() != n || st.policy_cov.cols() != n))) {
      throw InputError("learn: the checkpoint does not fit these settings (run " + std::to_string(st.run) + ", set " +
                       std::to_string(st.set) + ", " + std::to_string(n) + " weights)");
    }
    result = st.partial;
    zero_means = st.zero_means;
    first_run = st.run;
    first_set = st.set;
  } else {
    result.sets.resize(static_cast<std::size_t>(o.updates + 1));
    for (int s = 0; s <= o.updates; ++s) result.sets[static_cast<std::size_t>(s)].set = s;
  }
  const double wall_before = result.wall_s;  // spent by the runs this one resumes
  const auto checkpoint = [&](int run, int set, const learning::GaussianPolicy* policy, const Rng* rng) {
    if (!o.on_checkpoint) return;
    LearnState st;
    st.run = run;
    st.set = set;
    if (policy != nullptr) {
      st.policy_mean = policy->mean();
      st.policy_cov = policy->cov();
      st.rng = rng->state();
    }
    st.partial = result;
    st.partial.wall_s = wall_before + std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    st.zero_means = zero_means;
    o.on_checkpoint(st);
  };
  for (int run = first_run; run < o.runs; ++run) {
    const bool resumed = run == first_run && first_set > 0;
    learning::GaussianPolicy policy = resumed ? learning::GaussianPolicy(o.resume->policy_mean, o.resume->policy_cov)
                                              : learning::GaussianPolicy::isotropic(Eigen::VectorXd::Zero(n), o.initial_sigma);
    Rng rng = resumed ? Rng::from_state(o.resume->rng) : Rng(seed).split(0xF00D + static_cast<std::uint64_t>(run));
    if (o.on_policy) o.on_policy(run, resumed ? first_set : 0, policy.mean());
    for (int set = resumed ? first_set : 0; set <= o.updates; ++set) {
      const Eigen::MatrixXd thetas = policy.sample(o.episodes, rng);
      std::vector<std::uint64_t> seeds;
      for (int e = 0; e < o.episodes; ++e) seeds.push_back(episode_seed(seed, run, set, e));
      const auto results = run_episodes(runner, thetas, seeds, o.threads, o.cancel);
      SetStats& stats = result.sets[static_cast<std::size_t>(set)];
      for (const auto& r : results) {
        stats.failed += r.status == EpisodeStatus::kOk ? 0 : 1;
        result.simulated_s += r.simulated_s;
      }
      const std::string which = "run " + std::to_string(run + 1) + ", set " + std::to_string(set);
      const Eigen::VectorXd rewards = set_rewards(results, which, exploration_advice(o));
      stats.run_mean.push_back(rewards.mean());
      result.episodes_run += o.episodes;
      if (set < o.updates) {
        learning::RepsOptions ro;
        ro.epsilon = o.epsilon;
        const learning::RepsUpdate up = learning::reps_update(thetas, rewards, ro);
        stats.kl.push_back(up.kl);
        policy = up.policy();
        if (o.on_policy) o.on_policy(run, set + 1, policy.mean());
      }
      checkpoint(run, set + 1, &policy, &rng);
      if (progress) progress(run, set, stats);
    }
    result.final_mean.push_back(policy.mean());
    // Baseline on the first set's seeds: the demonstrated movement without feedback.
    std::vector<std::uint64_t> seeds;
    for (int e = 0; e < o.episodes; ++e) seeds.push_back(episode_seed(seed, run, 0, e));
    const auto zero = run_episodes(runner, Eigen::MatrixXd::Zero(o.episodes, n), seeds, o.threads, o.cancel);
    const std::string which = "run " + std::to_string(run + 1) + ", zero-feedback baseline";
    zero_means.push_back(set_rewards(zero, which, kBaselineAdvice).mean());
    result.episodes_run += o.episodes;
    checkpoint(run + 1, 0, nullptr, nullptr);
  }
  for (auto& s : result.sets) mean_and_error(s.run_mean, s.mean, s.standard_error);
  mean_and_error(zero_means, result.zero_feedback_mean, result.zero_feedback_standard_error);
  result.final_mean_over_runs = Eigen::VectorXd::Zero(n);
  for (const auto& m : result.final_mean) result.final_mean_over_runs += m / static_cast<double>(o.runs);
  // A weight that matters ends with the same sign in every run; one without effect drifts with the
  // exploration noise. Its standard error over runs tells the two apart.
  result.final_standard_error = Eigen::VectorXd::Zero(n);
  const auto runs = static_cast<double>(result.final_mean.size());
  if (runs > 1) {
    for (Eigen::Index i = 0; i < n; ++i) {
      double var = 0.0;
      for (const auto& m : result.final_mean) var += (m[i] - result.final_mean_over_runs[i]) * (m[i] - result.final_mean_over_runs[i]);
      result.final_standard_error[i] = std::sqrt(var / (runs - 1) / runs);
    }
  }
  result.wall_s = wall_before + std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace tactus::tasks
