// The scraping task end to end: demonstrations -> skill -> closed-loop episodes -> learning.
// tactus-test-labels: one-process
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "algorithms/common/error.hpp"
#include "engine/io/recording.hpp"
#include "engine/io/skill_json.hpp"
#include "engine/tasks/grasp_collection.hpp"
#include "engine/tasks/localization_eval.hpp"
#include "engine/tasks/demonstration.hpp"
#include "engine/tasks/episode.hpp"
#include "engine/tasks/learning.hpp"
#include "engine/tasks/skill.hpp"
#include "taught_skill.hpp"

namespace tactus {
namespace {

class Scraping : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = std::filesystem::temp_directory_path() / ("tactus_scraping_" + std::to_string(::getpid()));
    taught_ = testing::teach_scrape_skill(scene::load_scene("scrape"), dir_).release();
    summaries_ = taught_->summaries;
    report_ = &taught_->report;
    skill_ = taught_->skill.get();
  }
  static void TearDownTestSuite() {
    delete taught_;
    std::filesystem::remove_all(dir_);
  }
  static testing::TaughtSkill* taught_;
  static std::filesystem::path dir_;
  static std::vector<tasks::DemonstrationSummary> summaries_;
  static tasks::Skill* skill_;
  static tasks::SkillBuildReport* report_;
};
std::filesystem::path Scraping::dir_;
std::vector<tasks::DemonstrationSummary> Scraping::summaries_;
tasks::Skill* Scraping::skill_ = nullptr;
tasks::SkillBuildReport* Scraping::report_ = nullptr;
testing::TaughtSkill* Scraping::taught_ = nullptr;

TEST_F(Scraping, SkillFindsDownScrapeAndBackInOrder) {
  const auto& s = *skill_;
  ASSERT_EQ(s.phase_count(), 3);
  ASSERT_EQ(s.feedback_size(), 18);
  EXPECT_GE(testing::demos_whose_phases_match_the_script(s, summaries_), 3);
  // Kernels follow the phases in time order.
  EXPECT_EQ(s.phases.phase_of(0), 0);
  EXPECT_EQ(s.phases.phase_of(s.phases.kernels() - 1), 2);
  for (Eigen::Index i = 1; i < s.phases.kernels(); ++i) EXPECT_GE(s.phases.phase_of(i), s.phases.phase_of(i - 1));
  // The first component carries most of what changes when the blade touches the table.
  EXPECT_GT(s.pca.explained_variance_ratio()[0], 0.3);
}

TEST_F(Scraping, ZeroFeedbackOnThePlainTableReproducesTheDemonstratedSensation) {
  const tasks::EpisodeRunner plain(*skill_, scene::load_scene("scrape"));
  const tasks::EpisodeRunner elevated(*skill_, scene::load_scene("scrape-elevated"));
  const auto a = plain.run(Eigen::VectorXd::Zero(18), 7, true);
  const auto b = elevated.run(Eigen::VectorXd::Zero(18), 7);
  ASSERT_EQ(a.status, tasks::EpisodeStatus::kOk) << a.message;
  EXPECT_GT(a.reward, -3.0);
  EXPECT_LT(b.reward, 3.0 * a.reward);  // the higher table is felt
  // Before the blade touches and after it lifts, the hand feels what the demonstrations felt.
  const auto n = a.trace.sensed.cols();
  ASSERT_GT(n, 100);
  for (Eigen::Index k : {Eigen::Index(5), Eigen::Index(20), n - 10, n - 1}) {
    EXPECT_LT((a.trace.sensed.col(k) - a.trace.desired.col(k)).norm(), 0.5) << "frame " << k;
  }
  // In between it feels the contact: the sensed signal moves by several of its spreads.
  double excursion = 0;
  for (Eigen::Index k = 0; k < n; ++k) excursion = std::max(excursion, (a.trace.sensed.col(k) - a.trace.sensed.col(0)).norm());
  EXPECT_GT(excursion, 1.0);
}

TEST_F(Scraping, LearningBeatsZeroFeedbackOnTheElevatedTable) {
  tasks::LearnOptions o;
  o.updates = 4;
  o.episodes = 10;
  o.runs = 1;
  o.threads = 2;
  const auto scene = scene::load_scene("scrape-elevated");
  const auto r = tasks::learn_feedback(*skill_, scene, o, 11);
  ASSERT_EQ(r.sets.size(), 5u);
  EXPECT_GT(r.sets.back().mean, r.sets.front().mean);  // the sets improve as the policy learns
  const testing::LearnedAndZero rewards = testing::learned_and_zero_rewards(*skill_, scene, r.final_mean_over_runs);
  EXPECT_GT(rewards.learned, rewards.zero);
}

TEST_F(Scraping, LearningGivesTheSameBytesOnOneOrTwoThreads) {
  tasks::LearnOptions o;
  o.updates = 1;
  o.episodes = 4;
  o.runs = 1;
  o.threads = 1;
  const auto scene = scene::load_scene("scrape-ramp");
  const auto a = tasks::learn_feedback(*skill_, scene, o, 5);
  o.threads = 2;
  const auto b = tasks::learn_feedback(*skill_, scene, o, 5);
  ASSERT_EQ(a.sets.size(), b.sets.size());
  for (std::size_t s = 0; s < a.sets.size(); ++s) EXPECT_EQ(a.sets[s].run_mean, b.sets[s].run_mean);
  EXPECT_EQ(a.final_mean_over_runs, b.final_mean_over_runs);
}

TEST_F(Scraping, SkillFileRoundTrips) {
  tasks::Skill learned = *skill_;
  learned.feedback_theta = Eigen::VectorXd::LinSpaced(18, -1.0, 1.0);
  const auto path = dir_ / "skill.json";
  io::save_skill(path, learned);
  const tasks::Skill back = io::load_skill(path);
  EXPECT_EQ(io::skill_to_json(back).dump(), io::skill_to_json(learned).dump());
  EXPECT_EQ(back.feedback_theta, learned.feedback_theta);
}

// Voting alignment: a voting model of the spatula (fitted on simulated grasps, as
// `localize fit` does) localizes every demonstration's first image; the skill stores the model and
// its episodes localize their own first image with it.
TEST_F(Scraping, VotingAlignmentLocalizesEachFirstImageAndTravelsWithTheSkill) {
  const auto object = scene::load_object("spatula");
  tasks::GraspCollectionOptions gc;
  gc.count = 40;  // the thesis's dataset size
  const io::GraspDataset data = tasks::collect_grasps(scene::load_scene("grasp"), object, gc, 11);
  const tasks::LocalizationSetup setup;
  std::vector<int> all(data.grasps.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  auto file = std::make_shared<io::LocalizationModelFile>();
  file->object = "spatula";
  file->features = setup.features;
  file->model = localization::fit_model(localization::Method::kVoting, tasks::training_grasps(data, all, setup), setup.params, 0);

  std::vector<io::Recording> demos;
  std::vector<std::string> names;
  for (int i = 0; i < 4; ++i) {
    const auto path = dir_ / ("demo_" + std::to_string(i) + ".jsonl");
    demos.push_back(io::read_recording(path));
    names.push_back(path.string());
  }
  tasks::SkillBuildOptions o;
  o.alignment = tasks::Alignment::kVoting;
  EXPECT_THROW((void)tasks::build_skill(demos, names, o), InputError);  // no model given
  o.localizer = file;
  tasks::SkillBuildReport report;
  const tasks::Skill voting = tasks::build_skill(demos, names, o, &report);
  ASSERT_EQ(report.first_pose.size(), 4u);
  for (std::size_t d = 0; d < demos.size(); ++d) {
    const auto& truth = *demos[d].frames.front().object_in_hand;
    const Se2& e = report.first_pose[d];
    // Inexact (8 x 8 cells of 2 cm), but the right mode: the spatula's half-turn rival is 180 degrees off.
    EXPECT_LT(100.0 * std::hypot(e.x - 0.01 * truth.x_cm, e.y - 0.01 * truth.y_cm), 3.0) << d;
    EXPECT_LT(std::abs(rad_to_deg(angle_diff(e.theta, deg_to_rad(truth.angle_deg)))), 30.0) << d;
    // Demonstrations grasped alike localize alike, which is what the alignment needs.
    const Se2& e0 = report.first_pose[0];
    EXPECT_LT(100.0 * std::hypot(e.x - e0.x, e.y - e0.y), 1.0) << d;
    EXPECT_LT(std::abs(rad_to_deg(angle_diff(e.theta, e0.theta))), 3.0) << d;
  }
  EXPECT_EQ(voting.phase_count(), 3);

  // The file carries the model: loading gives the same skill, and an execution localizes with it.
  const auto path = dir_ / "skill_voting.json";
  io::save_skill(path, voting);
  const tasks::Skill back = io::load_skill(path);
  ASSERT_NE(back.localizer, nullptr);
  EXPECT_EQ(io::skill_to_json(back).dump(), io::skill_to_json(voting).dump());
  const auto r = tasks::EpisodeRunner(back, scene::load_scene("scrape")).run(Eigen::VectorXd::Zero(18), 7);
  ASSERT_EQ(r.status, tasks::EpisodeStatus::kOk) << r.message;
  EXPECT_GT(r.reward, -3.0);  // the same bound as the true-pose skill's reproduction
}

TEST_F(Scraping, ASetInWhichEveryEpisodeLosesTheToolIsAnInputErrorSayingWhatToChange) {
  tasks::LearnOptions o;
  o.updates = 1;
  o.episodes = 2;
  o.runs = 1;
  o.threads = 1;
  o.initial_sigma = 100.0;  // feedback weights this large throw the spatula out of the grip
  try {
    (void)tasks::learn_feedback(*skill_, scene::load_scene("scrape-ramp"), o, 3);
    ADD_FAILURE() << "learning with every episode failing gave a result";
  } catch (const InputError& e) {
    const std::string m = e.what();
    // Which set loses every episode first depends on the exploration's draws; the message names it.
    EXPECT_NE(m.find("run 1, set "), std::string::npos) << m;
    EXPECT_NE(m.find("every episode of the set failed"), std::string::npos) << m;
    EXPECT_NE(m.find("sigma 100"), std::string::npos) << m;
    EXPECT_NE(m.find("--sigma"), std::string::npos) << m;
  }
}

TEST_F(Scraping, EpisodeRejectsBadInput) {
  const tasks::EpisodeRunner runner(*skill_, scene::load_scene("scrape"));
  EXPECT_THROW((void)runner.run(Eigen::VectorXd::Zero(5), 1), InputError);  // 18 weights expected
  scene::SceneSpec empty_hand = scene::load_scene("scrape");
  empty_hand.objects.clear();
  EXPECT_THROW(tasks::EpisodeRunner(*skill_, empty_hand), InputError);
}

}  // namespace
}  // namespace tactus
