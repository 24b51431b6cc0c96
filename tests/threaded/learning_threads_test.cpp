// tactus-test-labels: threaded
//
// The threaded parts of learning, for the ThreadSanitizer stage of CI (scripts/ci-sanitize.sh):
// learn_feedback's episodes on a pool of threads, and the studio's background learning
// (app::LearningController, which has no GUI code) polled from this thread as the UI frame does.
// Built from app/learning_controller.cpp alone, so neither the app nor the renderer is needed.
// Small on purpose (a few episodes of the skill in the skill corpus); nothing here depends on
// timing: waits are for states, never for durations.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>
#include <thread>

#include "app/learning_controller.hpp"
#include "engine/io/skill_json.hpp"
#include "engine/scene/scene_spec.hpp"
#include "engine/tasks/learning.hpp"

namespace tactus {
namespace {

std::shared_ptr<const tasks::Skill> corpus_skill() {
  static const auto skill = std::make_shared<const tasks::Skill>(io::load_skill(
      std::filesystem::path(TACTUS_TEST_DATA_DIR) / ".." / "fuzz" / "corpus" / "skill" / "scrape_2_demos_5_kernels.json"));
  return skill;
}

template <class Done>
void wait_until(Done done) {
  while (!done()) std::this_thread::sleep_for(std::chrono::milliseconds(20));
}

tasks::LearnOptions small_learning(int threads) {
  tasks::LearnOptions o;
  o.updates = 1;
  o.episodes = 2;
  o.runs = 1;
  o.initial_sigma = 0.3;  // small exploration: no episode of this tiny learning loses the tool
  o.threads = threads;
  return o;
}

// The studio's learning panel set to small_learning()'s episodes and exploration, on two threads.
void set_up_small_learning(app::LearningController& L, int updates, int runs) {
  const tasks::LearnOptions o = small_learning(2);
  L.set_skill(corpus_skill(), "corpus");
  L.settings.scene = "scrape-ramp";
  L.settings.updates = updates;
  L.settings.episodes = o.episodes;
  L.settings.runs = runs;
  L.settings.threads = o.threads;
  L.settings.initial_sigma = o.initial_sigma;
}

TEST(ThreadedLearning, EpisodesOnTwoThreadsGiveTheSerialResult) {
  const auto skill = corpus_skill();
  const auto scene = scene::load_scene("scrape-ramp");
  const auto serial = tasks::learn_feedback(*skill, scene, small_learning(1), 7);
  const auto parallel = tasks::learn_feedback(*skill, scene, small_learning(2), 7);
  ASSERT_EQ(serial.sets.size(), parallel.sets.size());
  for (std::size_t s = 0; s < serial.sets.size(); ++s) EXPECT_EQ(serial.sets[s].run_mean, parallel.sets[s].run_mean);
  EXPECT_EQ(serial.final_mean_over_runs, parallel.final_mean_over_runs);
  EXPECT_EQ(serial.episodes_run, parallel.episodes_run);
}

TEST(ThreadedLearning, StudioBackgroundLearningWhileTheUiPolls) {
  app::LearningController L;
  set_up_small_learning(L, 1, 1);
  L.settings.seed = 7;
  ASSERT_TRUE(L.start());
  // What the learning panel reads every frame while the job runs.
  wait_until([&] {
    L.poll();
    (void)L.rewards();
    (void)L.episodes_done();
    (void)L.current_run();
    (void)L.current_weights();
    return L.state() != app::LearningState::kRunning;
  });
  ASSERT_EQ(L.state(), app::LearningState::kDone) << L.error();
  EXPECT_EQ(L.episodes_done(), L.episodes_total());
  const auto direct = tasks::learn_feedback(*corpus_skill(), scene::load_scene("scrape-ramp"), small_learning(1), 7);
  EXPECT_EQ(L.learned_weights(), direct.final_mean_over_runs);
}

TEST(ThreadedLearning, StudioStopsAfterTheEpisodesInFlight) {
  app::LearningController L;
  set_up_small_learning(L, 20, 2);
  ASSERT_TRUE(L.start());
  // The first set is in the history (or the job ended, which the checks below then report).
  wait_until([&] {
    L.poll();
    return L.episodes_done() >= 2 || L.state() != app::LearningState::kRunning;
  });
  ASSERT_EQ(L.state(), app::LearningState::kRunning) << L.error();
  L.stop();
  wait_until([&] {
    L.poll();
    return L.state() != app::LearningState::kStopping;
  });
  EXPECT_EQ(L.state(), app::LearningState::kCancelled);
  EXPECT_LT(L.episodes_done(), L.episodes_total());
  ASSERT_FALSE(L.rewards().empty());
  EXPECT_TRUE(std::isfinite(L.rewards().front().mean));
}

TEST(ThreadedLearning, DestroyingARunningControllerStopsAndJoinsIt) {
  auto L = std::make_unique<app::LearningController>();
  L->set_skill(corpus_skill(), "corpus");
  L->settings.scene = "scrape-ramp";
  L->settings.updates = 20;
  L->settings.episodes = 2;
  L->settings.threads = 2;
  ASSERT_TRUE(L->start());
  L.reset();  // as closing the studio mid-learning: asks the job to stop and waits for it
  SUCCEED();
}

}  // namespace
}  // namespace tactus
