// The scraping loop one tactile frame at a time (tasks::ScrapeControl): frames per step, rewards
// that add up to the episode runner's, and target corrections that act on the physical world.
// tactus-test-labels: one-process
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "algorithms/common/error.hpp"
#include "engine/io/recording.hpp"
#include "engine/tasks/demonstration.hpp"
#include "engine/tasks/episode.hpp"
#include "engine/tasks/scrape_control.hpp"
#include "engine/tasks/skill.hpp"
#include "tests/algorithms/dmp/allocation_counter.hpp"

namespace tactus {
namespace {

class ScrapeControlTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const auto dir = std::filesystem::temp_directory_path() / ("tactus_scrape_control_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const auto scene = scene::load_scene("scrape");
    std::vector<io::Recording> demos;
    std::vector<std::string> names;
    for (int i = 0; i < 4; ++i) {
      const auto path = dir / ("demo_" + std::to_string(i) + ".jsonl");
      (void)tasks::record_scrape_demonstration(scene, tasks::ScrapeScript{}, 200 + i, path);
      demos.push_back(io::read_recording(path));
      names.push_back(path.filename().string());
    }
    std::filesystem::remove_all(dir);
    skill_ = new tasks::Skill(tasks::build_skill(demos, names, {}));
  }
  static void TearDownTestSuite() { delete skill_; }

  // Mean hand height over the frames of the skill's middle (scraping) phase, with a constant
  // target correction; also the episode's summed step rewards.
  struct Run {
    double scraping_hand_z_m = 0.0;
    double reward = 0.0;
    int scraping_frames = 0;
    tasks::EpisodeStatus status = tasks::EpisodeStatus::kOk;
  };
  static Run run_with(const Eigen::Vector3d& correction_m, std::uint64_t seed) {
    tasks::ScrapeControl c(*skill_, scene::load_scene("scrape"));
    c.reset(Eigen::VectorXd::Zero(skill_->feedback_size()), seed);
    Run r;
    while (!c.done()) {
      const tasks::ScrapeStep s = c.step(correction_m);
      r.reward += s.reward;
      if (s.frames == 1 && c.action_phase() == 1) {
        r.scraping_hand_z_m += c.hand_pose().translation().z();
        ++r.scraping_frames;
      }
    }
    r.status = c.status();
    if (r.scraping_frames > 0) r.scraping_hand_z_m /= r.scraping_frames;
    return r;
  }
  static tasks::Skill* skill_;
};
tasks::Skill* ScrapeControlTest::skill_ = nullptr;

TEST_F(ScrapeControlTest, EveryStepIsOneFrameOfControlAndTheStepRewardsAddUpToTheEpisodeRunners) {
  tasks::ScrapeControl c(*skill_, scene::load_scene("scrape-elevated"));
  const Eigen::VectorXd theta = Eigen::VectorXd::Constant(skill_->feedback_size(), 0.3);
  c.reset(theta, 5);
  const int per_frame = c.sensor().steps_per_frame();
  ASSERT_EQ(per_frame, 20);  // 1 kHz physics, 50 Hz frames
  double summed = 0.0;
  int steps = 0;
  while (!c.done()) {
    const long long before = c.control_steps();
    const tasks::ScrapeStep s = c.step();
    summed += s.reward;
    ++steps;
    if (!s.done) {
      EXPECT_EQ(s.frames, 1);
      EXPECT_EQ(c.control_steps() - before, per_frame) << "step " << steps;
    }
  }
  ASSERT_EQ(c.status(), tasks::EpisodeStatus::kOk) << c.message();
  EXPECT_EQ(c.control_steps(), c.total_control_steps());
  EXPECT_EQ(c.frames(), c.total_control_steps() / per_frame);
  EXPECT_EQ(steps, (c.total_control_steps() + per_frame - 1) / per_frame);
  const tasks::EpisodeResult whole = tasks::EpisodeRunner(*skill_, scene::load_scene("scrape-elevated")).run(theta, 5);
  EXPECT_EQ(whole.frames, c.frames());
  EXPECT_LT(whole.reward, -1.0);  // the raised table is felt: not a trivial zero
  EXPECT_NEAR(summed, whole.reward, 1e-9 * std::abs(whole.reward));
}

TEST_F(ScrapeControlTest, ALoweredTargetIsStoppedByTheTableAndFeltARaisedOneLiftsTheHand) {
  const Run plain = run_with(Eigen::Vector3d::Zero(), 3);
  const Run down = run_with(Eigen::Vector3d(0, 0, -0.01), 3);
  const Run up = run_with(Eigen::Vector3d(0, 0, 0.02), 3);
  ASSERT_EQ(plain.status, tasks::EpisodeStatus::kOk);
  ASSERT_EQ(down.status, tasks::EpisodeStatus::kOk);
  ASSERT_GT(plain.scraping_frames, 50);
  // While scraping the blade rests on the table: a target 1 cm lower moves the hand down by
  // less than 3 mm (the table carries the extra push) ...
  EXPECT_LT(down.scraping_hand_z_m, plain.scraping_hand_z_m);
  EXPECT_GT(down.scraping_hand_z_m, plain.scraping_hand_z_m - 0.003);
  // ... while a target 2 cm higher lifts it freely by most of that.
  EXPECT_GT(up.scraping_hand_z_m, plain.scraping_hand_z_m + 0.008);
  // Both move the sensation away from the demonstrated one: the step rewards say so.
  EXPECT_LT(down.reward, plain.reward);
  EXPECT_LT(up.reward, plain.reward);
}

TEST_F(ScrapeControlTest, CorrectionsAreClampedToTheirBound) {
  tasks::ScrapeControl a(*skill_, scene::load_scene("scrape"));
  tasks::ScrapeControl b(*skill_, scene::load_scene("scrape"));
  a.set_max_correction_m(0.005);
  b.set_max_correction_m(0.005);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(skill_->feedback_size());
  a.reset(zero, 9);
  b.reset(zero, 9);
  for (int i = 0; i < 40; ++i) {
    (void)a.step(Eigen::Vector3d(1.0, -1.0, 0.3));
    (void)b.step(Eigen::Vector3d(0.005, -0.005, 0.005));
  }
  EXPECT_EQ(a.world().state_vector(), b.world().state_vector());
  EXPECT_NEAR((a.target().translation() - a.dmp_position_m()).norm(), 0.005 * std::sqrt(3.0), 1e-12);
}

TEST_F(ScrapeControlTest, TheActionPhaseRunsThroughThePhasesInOrder) {
  tasks::ScrapeControl c(*skill_, scene::load_scene("scrape"));
  c.reset(Eigen::VectorXd::Zero(skill_->feedback_size()), 1);
  EXPECT_EQ(c.action_phase(), 0);
  EXPECT_DOUBLE_EQ(c.phase_z(), 1.0);
  int last = 0;
  std::vector<int> seen(static_cast<std::size_t>(skill_->phase_count()), 0);
  while (!c.done()) {
    (void)c.step();
    const int p = c.action_phase();
    ASSERT_GE(p, last);
    last = p;
    if (p < skill_->phase_count()) ++seen[static_cast<std::size_t>(p)];
  }
  for (int s = 0; s < skill_->phase_count(); ++s) EXPECT_GT(seen[static_cast<std::size_t>(s)], 10) << "phase " << s;
  EXPECT_LT(c.phase_z(), 0.1);
}

// A step's own work (target, DMP step, frame projection, reward) allocates nothing per step. The
// world's step underneath still allocates now and then while contacts change (a one-off probe:
// 13 allocations in these 2000 physics steps; stepping the world alone, 6, 2, 2, 0, 0, 0 in the
// following windows of 200 physics steps), so the bound is "fewer than one per step": one
// allocation per step would give at least 100.
TEST_F(ScrapeControlTest, AStepAllocatesNothingOfItsOwn) {
  if (!test::AllocationCounter::available()) GTEST_SKIP() << "malloc is interposed by a sanitizer";
  tasks::ScrapeControl c(*skill_, scene::load_scene("scrape-elevated"));
  c.reset(Eigen::VectorXd::Constant(skill_->feedback_size(), 0.2), 4);
  for (int i = 0; i < 100; ++i) (void)c.step(Eigen::Vector3d(0.001, 0, -0.002));  // into the scraping contact
  test::AllocationCounter counter;
  counter.start();
  for (int i = 0; i < 100; ++i) (void)c.step(Eigen::Vector3d(0.001, 0, -0.002));
  EXPECT_LT(counter.stop(), 100u) << "allocations in 100 steps (2 s of control)";
  EXPECT_EQ(c.status(), tasks::EpisodeStatus::kOk);
}

TEST_F(ScrapeControlTest, RejectsBadUse) {
  tasks::ScrapeControl c(*skill_, scene::load_scene("scrape"));
  EXPECT_THROW((void)c.step(), InputError);  // before reset
  EXPECT_THROW(c.reset(Eigen::VectorXd::Zero(3), 1), InputError);
  EXPECT_THROW(c.set_max_correction_m(-1.0), InputError);
  c.reset(Eigen::VectorXd::Zero(skill_->feedback_size()), 1);
  EXPECT_THROW((void)c.step(Eigen::Vector3d(0, std::nan(""), 0)), InputError);
  while (!c.done()) (void)c.step();
  EXPECT_THROW((void)c.step(), InputError);  // after the end
  scene::SceneSpec empty_hand = scene::load_scene("scrape");
  empty_hand.objects.clear();
  EXPECT_THROW(tasks::ScrapeControl(*skill_, empty_hand), InputError);
}

}  // namespace
}  // namespace tactus
