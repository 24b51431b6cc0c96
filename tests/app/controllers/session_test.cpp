// The real-time simulation session and the studio's intents and shortcuts, without a window.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "app/shortcuts.hpp"
#include "app/sim_session.hpp"
#include "app/studio.hpp"
#include "tests/app/studio_options.hpp"

namespace tactus::app {
namespace {

TEST(SimSession, StepsThePhysicsInRealTime) {
  SimSession s("scrape", 0, {}, [] { return 0.0; });
  const long long n0 = s.world().steps();
  const AdvanceResult r = s.advance(0.05);  // 50 ms of wall time at 1 kHz
  EXPECT_EQ(r.steps, 50);
  EXPECT_EQ(s.world().steps() - n0, 50);
  EXPECT_FALSE(r.budget_hit);
  s.set_speed(0.5);
  EXPECT_EQ(s.advance(0.05).steps, 25);
  s.set_running(false);
  EXPECT_EQ(s.advance(0.05).steps, 0);
  s.step(3);
  EXPECT_EQ(s.world().steps() - n0, 78);
  EXPECT_EQ(s.behind_s(), 0.0);
}

TEST(SimSession, DropsTimeBeyondTheBacklogAndStopsAtTheFrameBudget) {
  SessionSettings settings;
  settings.max_backlog_s = 0.1;
  settings.frame_budget_s = 0.010;
  double now = 0.0;
  SimSession s("scrape", 0, settings, [&now] { return now += 0.001; });  // every step "takes" ~1 ms
  const AdvanceResult r = s.advance(0.5);  // a half-second stall of the UI
  EXPECT_NEAR(r.dropped_s, 0.4, 1e-9);
  EXPECT_TRUE(r.budget_hit);
  EXPECT_LT(r.steps, 100);  // stopped at the budget, the rest is still owed
  EXPECT_GT(s.behind_s(), 0.39);
  EXPECT_EQ(s.frames_behind(), 1);
}

TEST(SimSession, SpeedIsClamped) {
  SimSession s("calibration", 0, {}, [] { return 0.0; });
  s.set_speed(100);
  EXPECT_DOUBLE_EQ(s.speed(), 4.0);
  s.set_speed(0);
  EXPECT_DOUBLE_EQ(s.speed(), 1.0 / 16.0);
}

TEST(SimSession, LoadsAnotherSceneInTheBackgroundAndReportsBadOnes) {
  SimSession s("scrape", 0, {}, [] { return 0.0; });
  const long long g = s.generation();
  s.request_load("grasp");
  EXPECT_TRUE(s.loading());
  for (int i = 0; i < 600 && s.loading(); ++i) {
    s.advance(0.001);  // the old scene keeps running meanwhile
    s.poll();
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_FALSE(s.loading());
  EXPECT_EQ(s.spec().name, "grasp");
  EXPECT_GT(s.generation(), g);
  s.request_load("nosuch");
  for (int i = 0; i < 600 && s.loading(); ++i) {
    s.poll();
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_EQ(s.spec().name, "grasp");
  EXPECT_NE(s.load_error().find("nosuch"), std::string::npos) << s.load_error();
}


TEST(Studio, IntentsDriveTheSessionAndTheGripper) {
  Studio s(deterministic_options("scrape"));
  EXPECT_TRUE(s.session().running());
  s.apply(intent::TogglePlay{});
  EXPECT_FALSE(s.session().running());
  const long long n = s.session().world().steps();
  s.apply(intent::Step{20});
  EXPECT_EQ(s.session().world().steps(), n + 20);
  s.apply(intent::ScaleSpeed{2.0});
  EXPECT_DOUBLE_EQ(s.session().speed(), 2.0);
  s.apply(intent::SetGripForce{10.0});
  s.apply(intent::AdjustGripForce{-1.0});
  EXPECT_DOUBLE_EQ(s.session().world().gripper().grip_force_n(), 9.0);
  s.apply(intent::SetGripForce{1e6});
  EXPECT_DOUBLE_EQ(s.session().world().gripper().grip_force_n(), 100.0);
  s.apply(intent::OpenJaws{0.1});
  EXPECT_FALSE(s.session().world().gripper().closing());
  s.apply(intent::ToggleJaws{});
  EXPECT_TRUE(s.session().world().gripper().closing());
  const long long g = s.session().generation();
  s.apply(intent::ResetScene{});
  EXPECT_EQ(s.session().generation(), g + 1);
  EXPECT_EQ(s.session().world().steps(), 0);
  s.camera().orbit(100, 0);
  s.apply(intent::ResetView{});
  EXPECT_DOUBLE_EQ(s.camera().yaw_deg, render::OrbitCamera{}.yaw_deg);
  s.apply(intent::ToggleHelp{});
  EXPECT_TRUE(s.view().show_help);
  s.apply(intent::CancelDrag{});  // Esc closes the help first
  EXPECT_FALSE(s.view().show_help);
  s.apply(intent::Screenshot{"a.png"});
  EXPECT_EQ(s.take_screenshot_requests(), std::vector<std::string>{"a.png"});
  EXPECT_TRUE(s.take_screenshot_requests().empty());
  s.apply(intent::Quit{});
  EXPECT_TRUE(s.quit_requested());
}

TEST(Studio, KeyPressesBecomeIntentsUnlessTheGuiTypes) {
  Studio s(deterministic_options("scrape"));
  FrameInput in;
  in.viewport = {300, 0, 600, 800};
  in.keys = {{Key::kSpace, {}}};
  s.frame(in);
  EXPECT_FALSE(s.session().running());
  in.ui_has_keyboard = true;  // typing into a field: Space is a character
  s.frame(in);
  EXPECT_FALSE(s.session().running());
  in.ui_has_keyboard = false;
  in.keys = {{Key::kR, {}}};  // plain R is not a shortcut (Ctrl+R is)
  const long long g = s.session().generation();
  s.frame(in);
  EXPECT_EQ(s.session().generation(), g);
  in.keys = {{Key::kR, {false, true, false}}};
  s.frame(in);
  EXPECT_EQ(s.session().generation(), g + 1);
}

TEST(Shortcuts, EveryShortcutHasAKeyNameAndNoTwoShareAKey) {
  const auto& table = shortcuts();
  ASSERT_FALSE(table.empty());
  for (std::size_t i = 0; i < table.size(); ++i) {
    EXPECT_STRNE(key_name(table[i].key), "?");
    EXPECT_EQ(key_from_name(key_name(table[i].key)), table[i].key);
    EXPECT_FALSE(table[i].action.empty());
    for (std::size_t j = i + 1; j < table.size(); ++j) {
      EXPECT_FALSE(table[i].key == table[j].key && table[i].mods == table[j].mods) << table[i].keys;
    }
  }
  EXPECT_TRUE(intent_for({Key::kF1, {}}).has_value());
  EXPECT_FALSE(intent_for({Key::kUnknown, {}}).has_value());
}

}  // namespace
}  // namespace tactus::app
