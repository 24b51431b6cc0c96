// The studio's skill side without a window: building a skill from the session's demonstrations in
// the background gives the same file as `skill build`'s code path; a skill run in the studio's own
// world gives the reward of tasks::EpisodeRunner; background REPS reports a reward history equal
// to learn_feedback's, and stops when asked.
// tactus-test-labels: one-process
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <imgui.h>

#include "app/frame_timer.hpp"
#include "app/learning_controller.hpp"
#include "app/studio.hpp"
#include "app/ui.hpp"
#include "app/localization_controller.hpp"
#include "app/recording_controller.hpp"
#include "app/skill_run_controller.hpp"
#include "engine/io/skill_json.hpp"
#include "engine/tasks/demonstration.hpp"
#include "engine/tasks/episode.hpp"

namespace tactus::app {
namespace {

namespace fs = std::filesystem;

std::string bytes_of(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Waits for background work without asserting anything about wall time.
template <class Done>
void wait_until(Done done) {
  while (!done()) std::this_thread::sleep_for(std::chrono::milliseconds(20));
}

class SkillStudio : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("tactus_app_skill_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "demos");
    const auto scene = scene::load_scene("scrape");
    for (int i = 0; i < 3; ++i) {
      tasks::record_scrape_demonstration(scene, tasks::ScrapeScript{}, 300 + i, dir_ / "demos" / ("demo_0" + std::to_string(i) + ".jsonl"));
    }
    // Through the recording controller, as the panel does it: add the folder, build in the background.
    SimSession session("scrape", 0, {}, [] { return 0.0; });
    RecordingSettings s;
    s.dir = dir_ / "demos";
    s.figures = false;
    RecordingController rec(session, s, [] { return 0.0; });
    EXPECT_EQ(rec.add_folder(s.dir), 3);
    EXPECT_TRUE(rec.build_skill({}));
    EXPECT_TRUE(rec.building());
    wait_until([&] {
      rec.update();
      return !rec.building() && (rec.last_skill() || !rec.build_error().empty());
    });
    ASSERT_TRUE(rec.last_skill().has_value()) << rec.build_error();
    skill_ = rec.last_skill()->skill;
    skill_path_ = rec.last_skill()->path;
  }
  static void TearDownTestSuite() {
    skill_.reset();
    fs::remove_all(dir_);
  }
  static fs::path dir_;
  static fs::path skill_path_;
  static std::shared_ptr<const tasks::Skill> skill_;
};
fs::path SkillStudio::dir_;
fs::path SkillStudio::skill_path_;
std::shared_ptr<const tasks::Skill> SkillStudio::skill_;

TEST_F(SkillStudio, TheBuiltSkillFileIsTheOneSkillBuildWrites) {
  EXPECT_EQ(skill_path_.filename(), "skill_03.json");  // numbered after the folder's demo_00 .. demo_02
  // What `tactus-headless skill build --demos DIR` does: every recording of DIR, named by its path.
  std::vector<io::Recording> demos;
  std::vector<std::string> names;
  for (const auto& f : io::recording_files(dir_ / "demos")) {
    demos.push_back(io::read_recording(f));
    names.push_back(f.string());
  }
  const fs::path direct = dir_ / "direct.json";
  io::save_skill(direct, tasks::build_skill(demos, names, {}));
  const std::string a = bytes_of(skill_path_), b = bytes_of(direct);
  ASSERT_FALSE(a.empty());
  EXPECT_EQ(a, b);
  EXPECT_EQ(io::load_skill(skill_path_).feedback_size(), skill_->feedback_size());
}

// Runs `theta` to the end in a session of `scene` with `seed`, one UI frame per 50 physics steps.
SkillRunResult run_in_session(const std::shared_ptr<const tasks::Skill>& skill, const Eigen::VectorXd& theta,
                              const std::string& scene, std::uint64_t seed, std::vector<float>* desired0 = nullptr) {
  SimSession session(scene, seed, {}, [] { return 0.0; });
  SkillRunController run(session);
  session.step(123);  // the run must start from a fresh world, whatever happened before
  run.start(skill, theta, "test");
  EXPECT_TRUE(run.running());
  while (run.running()) {
    session.advance(0.05);
    run.update();
  }
  run.update();
  EXPECT_EQ(run.components(), skill->components());
  if (desired0 != nullptr) {
    const Series& d = run.desired()[0];
    for (int i = 0; i < d.size(); ++i) desired0->push_back(d.data()[(d.offset() + i) % d.capacity()]);
  }
  EXPECT_EQ(run.results().size(), 1u);
  return run.results().empty() ? SkillRunResult{} : run.results().back();
}

TEST_F(SkillStudio, ASkillRunInTheStudioWorldGivesTheEpisodeRunnersReward) {
  const auto scene = scene::load_scene("scrape-elevated");
  const tasks::EpisodeRunner runner(*skill_, scene);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(skill_->feedback_size());
  Eigen::VectorXd some = Eigen::VectorXd::LinSpaced(skill_->feedback_size(), -0.6, 0.6);
  for (const Eigen::VectorXd& theta : {zero, some}) {
    const tasks::EpisodeResult expected = runner.run(theta, 7, true);
    std::vector<float> desired0;
    const SkillRunResult got = run_in_session(skill_, theta, "scrape-elevated", 7, &desired0);
    EXPECT_EQ(got.status, expected.status);
    EXPECT_EQ(got.frames, expected.frames);
    EXPECT_DOUBLE_EQ(got.reward, expected.reward);
    // The live series hold the episode's desired trajectory (the last frames, as many as fit).
    ASSERT_FALSE(desired0.empty());
    const auto n = expected.trace.desired.cols();
    EXPECT_FLOAT_EQ(desired0.back(), static_cast<float>(expected.trace.desired(0, n - 1)));
  }
}

TEST_F(SkillStudio, BackgroundLearningReportsTheRewardsOfLearnFeedback) {
  LearningController L;
  L.set_skill(skill_, skill_path_.string());
  L.settings.scene = "scrape-ramp";
  L.settings.updates = 1;
  L.settings.episodes = 2;
  L.settings.runs = 2;
  L.settings.seed = 5;
  L.settings.initial_sigma = 0.3;  // small exploration: no episode of this tiny learning loses the tool
  ASSERT_TRUE(L.start());
  EXPECT_FALSE(L.start());  // one at a time
  wait_until([&] {
    L.poll();
    return L.state() != LearningState::kRunning;
  });
  ASSERT_EQ(L.state(), LearningState::kDone) << L.error();
  // The same learning, called directly, without hooks.
  tasks::LearnOptions o;
  o.updates = 1;
  o.episodes = 2;
  o.runs = 2;
  o.initial_sigma = 0.3;
  const auto direct = tasks::learn_feedback(*skill_, scene::load_scene("scrape-ramp"), o, 5);
  const auto points = L.rewards();
  ASSERT_EQ(points.size(), direct.sets.size());
  for (std::size_t s = 0; s < points.size(); ++s) {
    EXPECT_EQ(points[s].runs, 2);
    EXPECT_DOUBLE_EQ(points[s].mean, direct.sets[s].mean);
    EXPECT_DOUBLE_EQ(points[s].standard_error, direct.sets[s].standard_error);
    EXPECT_GT(points[s].standard_error, 0.0);  // two runs: real error bars
  }
  EXPECT_EQ(L.result()->final_mean_over_runs, direct.final_mean_over_runs);
  EXPECT_EQ(L.learned_weights(), direct.final_mean_over_runs);
  EXPECT_EQ(L.episodes_done(), direct.episodes_run);
  EXPECT_EQ(L.episodes_done(), L.episodes_total());
  EXPECT_EQ(L.current_weights().size(), skill_->feedback_size());
}

TEST_F(SkillStudio, StoppingLearningEndsItAfterTheEpisodesInFlight) {
  LearningController L;
  L.set_skill(skill_, "test");
  L.settings.scene = "scrape-ramp";
  L.settings.updates = 20;
  L.settings.episodes = 4;
  L.settings.runs = 3;
  ASSERT_TRUE(L.start());
  wait_until([&] { return L.episodes_done() >= 4; });  // the first set is in the history
  L.stop();
  EXPECT_EQ(L.state(), LearningState::kStopping);
  wait_until([&] {
    L.poll();
    return L.state() != LearningState::kStopping;
  });
  EXPECT_EQ(L.state(), LearningState::kCancelled);
  EXPECT_FALSE(L.result().has_value());
  EXPECT_LT(L.episodes_done(), L.episodes_total());
  ASSERT_FALSE(L.rewards().empty());
  EXPECT_EQ(L.rewards().front().set, 0);
  EXPECT_TRUE(std::isfinite(L.rewards().front().mean));
}

TEST(LearningController, WithoutASkillNothingStarts) {
  LearningController L;
  EXPECT_FALSE(L.start());
  EXPECT_EQ(L.state(), LearningState::kIdle);
  EXPECT_THROW(L.load_skill("/no/such/skill.json"), std::exception);
}

TEST(RewardPoints, MeanAndStandardErrorOverRuns) {
  const auto p = reward_points({{-3.0, -1.0}, {-1.0}});
  ASSERT_EQ(p.size(), 2u);
  EXPECT_DOUBLE_EQ(p[0].mean, -2.0);
  EXPECT_DOUBLE_EQ(p[0].standard_error, 1.0);  // sd sqrt(2) / sqrt(2)
  EXPECT_EQ(p[1].runs, 1);
  EXPECT_DOUBLE_EQ(p[1].standard_error, 0.0);
}

TEST(Localization, AGraspAtAChosenPoseIsLocalizedAndBecomesTheScene) {
  SimSession session("scrape", 0, {}, [] { return 0.0; });
  LocalizationController L(session);
  L.settings.object = "screwdriver";
  L.settings.method = localization::Method::kVoting;
  L.settings.training_grasps = 8;
  ASSERT_TRUE(L.fit());
  wait_until([&] {
    L.poll();
    return !L.fitting();
  });
  L.poll();
  ASSERT_TRUE(L.has_model()) << L.error();
  EXPECT_EQ(L.model(localization::Method::kVoting)->trained_on_grasps, 8);
  ASSERT_TRUE(L.grasp_at({0.0, 0.0, 90.0}));
  wait_until([&] {
    L.poll();
    return !L.grasping();
  });
  L.poll();
  ASSERT_TRUE(L.shown().has_value()) << L.error();
  const auto& shown = *L.shown();
  EXPECT_NEAR(shown.truth.angle_deg, 90.0, 15.0);  // settled near where it was put
  ASSERT_TRUE(shown.estimate.has_value());
  EXPECT_TRUE(shown.estimate->valid);
  EXPECT_GT(shown.estimate->observation_count, 0);
  EXPECT_TRUE(std::isfinite(shown.position_error_cm));
  // The grasp's world is the session's now: the viewport shows the held screwdriver.
  EXPECT_EQ(session.scene_source(), "grasp: screwdriver");
  ASSERT_NE(session.world().held_object(), nullptr);

  // A model file as `localize fit` writes it loads into another panel and localizes the same frame
  // to the same pose.
  const fs::path model = fs::temp_directory_path() / ("tactus_app_loc_" + std::to_string(::getpid()) + ".json");
  io::write_localization_model(model, *L.model(localization::Method::kVoting));
  LocalizationController other(session);
  other.settings.object = "hammer";
  other.load_model(model.string());
  fs::remove(model);
  EXPECT_EQ(other.settings.object, "screwdriver");
  ASSERT_TRUE(other.has_model());
  const auto again = localize_frame(*other.model(localization::Method::kVoting), shown.frame.pressure, 0);
  const auto first = localize_frame(*L.model(localization::Method::kVoting), shown.frame.pressure, 0);
  ASSERT_TRUE(again.valid);
  EXPECT_NEAR(again.pose.x, first.pose.x, 1e-9);
  EXPECT_NEAR(again.pose.y, first.pose.y, 1e-9);
  EXPECT_NEAR(again.pose.theta, first.pose.theta, 1e-9);
  EXPECT_THROW(other.load_model("/no/such/model.json"), std::exception);
}

// Every panel drawn by ImGui without a backend in the states the skill side gives them: a skill
// handed to the learning panel, a finished learning (reward plot with error bars, weights table),
// a skill run (desired vs sensed plots), a localized grasp (poses over the heat maps).
TEST_F(SkillStudio, PanelsDrawLearningSkillRunsAndLocalization) {
  ImGui::CreateContext();
  setup_imgui_style();
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(1280, 800);
  io.DeltaTime = 1.0f / 60.0f;
  unsigned char* pixels = nullptr;
  int w = 0, h = 0;
  io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);
  {
    StudioOptions so;
    so.scene = "scrape-elevated";
    so.clock = [] { return 0.0; };
    so.recording.dir = dir_ / "studio";
    Studio studio(so);
    StudioUi ui;
    FrameTimer timer;
    auto frame = [&] {
      ui.open_all_panels();
      ImGui::NewFrame();
      const UiLayout layout = compute_layout(1280, 800);
      ui.draw(studio, timer, layout);
      FrameInput in;
      in.viewport = layout.viewport;
      in.wall_dt_s = 0.05;
      studio.frame(in);
      ImGui::Render();
      EXPECT_GT(ImGui::GetDrawData()->TotalVtxCount, 1000);
    };
    LearningController& L = studio.learning();
    L.set_skill(skill_, skill_path_.string());
    L.settings.scene = "scrape-elevated";
    L.settings.updates = 1;
    L.settings.episodes = 2;
    L.settings.runs = 2;
    L.settings.initial_sigma = 0.3;
    ASSERT_TRUE(L.start());
    while (L.state() == LearningState::kRunning) {
      frame();
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    ASSERT_EQ(L.state(), LearningState::kDone) << L.error();
    frame();
    studio.skill_run().start(skill_, L.learned_weights(), "learned");
    for (int i = 0; i < 40; ++i) frame();  // 2 s of the run
    EXPECT_TRUE(studio.skill_run().running());
    EXPECT_GT(studio.skill_run().sensed()[0].size(), 50);
    studio.skill_run().stop();
    LocalizationController& loc = studio.localization();
    loc.settings.training_grasps = 5;
    ASSERT_TRUE(loc.fit());
    while (loc.fitting()) {
      frame();
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    frame();
    ASSERT_TRUE(loc.has_model()) << loc.error();
    ASSERT_TRUE(loc.grasp_random());
    while (loc.grasping()) {
      frame();
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    frame();
    ASSERT_TRUE(loc.shown().has_value()) << loc.error();
    for (int i = 0; i < 3; ++i) frame();
    EXPECT_EQ(studio.session().scene_source(), "grasp: screwdriver");
  }
  ImGui::DestroyContext();
}

TEST_F(SkillStudio, ASkillBuiltInTheStudioGoesToTheLearningPanel) {
  StudioOptions so;
  so.scene = "scrape";
  so.clock = [] { return 0.0; };
  so.recording.dir = dir_ / "demos";
  so.recording.figures = false;
  Studio studio(so);
  ASSERT_EQ(studio.recording().add_folder(so.recording.dir), 3);
  ASSERT_TRUE(studio.recording().build_skill({}));
  FrameInput in;
  in.viewport = {300, 0, 600, 800};
  wait_until([&] {
    studio.frame(in);
    return studio.learning().skill() != nullptr || !studio.recording().build_error().empty();
  });
  ASSERT_NE(studio.learning().skill(), nullptr) << studio.recording().build_error();
  EXPECT_EQ(studio.learning().skill_source(), studio.recording().last_skill()->path.string());
  EXPECT_EQ(studio.learning().skill()->feedback_size(), 18);
}

}  // namespace
}  // namespace tactus::app
