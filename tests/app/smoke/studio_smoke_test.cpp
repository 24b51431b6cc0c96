// End-to-end: the real `tactus` binary on a private Xvfb (scripts/with-xvfb.sh), driven by real X mouse events (xdotool,
// scripts/studio-smoke.sh) and by an input script. The gripper is dragged down until the held
// spatula presses on the table; the app's exit summary must show the drag, the contact and the
// tactile signals, and its screenshot must show a scene (not a blank window). Frame rate and
// launch time are in the summary (measured, not asserted).
#include <gtest/gtest.h>
#include <Eigen/Core>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <csignal>
#include <chrono>
#include <set>
#include <string>
#include <thread>

#include "engine/io/recording.hpp"

#include "tests/app/smoke/shell.hpp"

namespace {

namespace fs = std::filesystem;

using tactus::smoke::have;
using tactus::smoke::kSource;
using tactus::smoke::shell;

// A private Xvfb (1280 x 800) whose display number the server picks itself: parallel test runs, and
// other people's xvfb-run, never share a display with this one.
std::string with_xvfb() { return (kSource / "scripts" / "with-xvfb.sh").string() + " "; }

class StudioSmoke : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("tactus_smoke_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }
  nlohmann::json summary() const {
    std::ifstream in(dir_ / "summary.json");
    EXPECT_TRUE(in.good()) << "no summary.json in " << dir_;
    return nlohmann::json::parse(in);
  }
  // Checks common to both drags: real contact, real tactile signals, a screenshot of a scene.
  void expect_pressed_into_table(const nlohmann::json& s, const fs::path& screenshot) const {
    const auto& t = s.at("tactile");
    EXPECT_EQ(s.at("drag").at("drags").get<int>(), 1) << s.dump(2);
    EXPECT_GT(s.at("drag").at("max_desired_offset_m").get<double>(), 0.08);
    EXPECT_GT(t.at("frames").get<long long>(), 100);
    EXPECT_GT(t.at("frames_with_pressure").get<long long>(), 0);
    EXPECT_GT(std::max(t.at("max_pressure_kpa")[0].get<double>(), t.at("max_pressure_kpa")[1].get<double>()), 0.0);
    EXPECT_GT(t.at("max_surface_contact_n").get<double>(), 5.0) << "the spatula pressed on the table";
    EXPECT_GT(t.at("max_pressure_change_kpa").get<double>(), 2.0) << "and the pads felt it";
    EXPECT_GT(s.at("fps_mean").get<double>(), 0.0);
    EXPECT_GT(s.at("launch_to_first_frame_s").get<double>(), 0.0);

    const cv::Mat img = cv::imread(screenshot.string(), cv::IMREAD_COLOR);
    ASSERT_FALSE(img.empty()) << screenshot;
    EXPECT_EQ(img.cols, 1280);
    EXPECT_EQ(img.rows, 800);
    cv::Scalar mean, stddev;
    cv::meanStdDev(img, mean, stddev);
    EXPECT_GT(stddev[0] + stddev[1] + stddev[2], 30.0) << "screenshot is (nearly) blank";
    std::set<int> colours;
    for (int y = 0; y < img.rows; y += 4) {
      for (int x = 0; x < img.cols; x += 4) {
        const cv::Vec3b c = img.at<cv::Vec3b>(y, x);
        colours.insert(c[0] << 16 | c[1] << 8 | c[2]);
      }
    }
    EXPECT_GT(colours.size(), 200u);
    // The 3D view's centre column is not the panels' background.
    const cv::Vec3b centre = img.at<cv::Vec3b>(500, 600);
    const cv::Vec3b panel = img.at<cv::Vec3b>(790, 150);
    EXPECT_NE(centre, panel);
  }
  fs::path dir_;
};

// The largest cell pressure of each frame, and how many frames press at all.
struct PressureSummary {
  long long frames = 0, with_pressure = 0;
  double max_rise_kpa = 0.0;  // largest cell increase over the first frame
};
PressureSummary pressure_summary(const tactus::io::Recording& r) {
  PressureSummary p;
  p.frames = static_cast<long long>(r.frames.size());
  for (const auto& f : r.frames) {
    const auto& kpa = f.sensors.pressure.pressure_kpa;
    if (kpa.size() > 0 && kpa.maxCoeff() > 0.0) ++p.with_pressure;
    if (kpa.size() == r.frames.front().sensors.pressure.pressure_kpa.size()) {
      p.max_rise_kpa = std::max(p.max_rise_kpa, (kpa - r.frames.front().sensors.pressure.pressure_kpa).maxCoeff());
    }
  }
  return p;
}

TEST(StudioCli, BadInputExitsWith2BeforeOpeningAWindow) {
  const std::string app = TACTUS_APP_BIN;
  EXPECT_EQ(shell("env -u DISPLAY -u WAYLAND_DISPLAY " + app + " --scene nosuch 2> /dev/null"), 2);
  EXPECT_EQ(shell(app + " --width 0 2> /dev/null"), 2);
  EXPECT_EQ(shell(app + " --frobnicate 2> /dev/null"), 2);
  EXPECT_EQ(shell(app + " --help > /dev/null"), 0);
}

TEST_F(StudioSmoke, XdotoolDragsTheGripperIntoTheTable) {
  if (!have("Xvfb") || !have("xdotool")) GTEST_SKIP() << "needs Xvfb and xdotool";
  const std::string cmd = with_xvfb() + (kSource / "scripts" / "studio-smoke.sh").string() + " " + TACTUS_APP_BIN +
                          " " + dir_.string() + " > " + (dir_ / "log.txt").string() + " 2>&1";
  ASSERT_EQ(shell(cmd), 0) << "see " << dir_ / "log.txt";
  const auto s = summary();
  expect_pressed_into_table(s, dir_ / "screenshot.png");
  EXPECT_GE(s.at("key_presses").get<int>(), 5) << "F5, F5, Ctrl+S, F1 and Escape arrived through X";
  // The recording made with real X keys holds the press.
  const auto& demos = s.at("recording").at("demonstrations");
  ASSERT_EQ(demos.size(), 1u) << s.at("recording").dump(2);
  const tactus::io::Recording r = tactus::io::read_recording(dir_ / "recordings" / "demo_00.jsonl");
  const PressureSummary p = pressure_summary(r);
  EXPECT_GT(p.frames, 50);
  EXPECT_GT(p.with_pressure, 0);
  EXPECT_GT(p.max_rise_kpa, 2.0) << "the blade pressed on the table while recording";
  EXPECT_FALSE(s.at("help_open_at_exit").get<bool>());
  std::cout << "[ measured ] xdotool run: " << s.at("fps_mean") << " fps mean, p95 frame " << s.at("frame_ms_p95")
            << " ms, launch to first frame " << s.at("launch_to_first_frame_s") << " s, sim behind after start-up "
            << s.at("sim_behind_after_startup_s") << " s\n";
}

TEST_F(StudioSmoke, InputScriptDragsTheGripperIntoTheTable) {
  if (!have("Xvfb")) GTEST_SKIP() << "needs Xvfb";
  const fs::path script = fs::path(TACTUS_TEST_DATA_DIR).parent_path() / "app" / "data" / "press_into_table.script";
  const std::string cmd = with_xvfb() + TACTUS_APP_BIN + " --input-script " + script.string() + " --summary " +
                          (dir_ / "summary.json").string() + " --screenshot " + (dir_ / "screenshot.png").string() +
                          " > " + (dir_ / "log.txt").string() + " 2>&1";
  ASSERT_EQ(shell(cmd), 0) << "see " << dir_ / "log.txt";
  expect_pressed_into_table(summary(), dir_ / "screenshot.png");
}

TEST_F(StudioSmoke, InputScriptDragsTheHandOfTheArm) {
  if (!have("Xvfb")) GTEST_SKIP() << "needs Xvfb";
  const fs::path script = fs::path(TACTUS_TEST_DATA_DIR).parent_path() / "app" / "data" / "drag_arm.script";
  const std::string cmd = with_xvfb() + TACTUS_APP_BIN + " --scene scrape-arm --input-script " + script.string() +
                          " --summary " + (dir_ / "summary.json").string() + " --screenshot " +
                          (dir_ / "screenshot.png").string() + " > " + (dir_ / "log.txt").string() + " 2>&1";
  ASSERT_EQ(shell(cmd), 0) << "see " << dir_ / "log.txt";
  const auto s = summary();
  EXPECT_EQ(s.at("drag").at("drags").get<int>(), 1) << s.dump(2);
  // The scene puts the hand at (0, 0, 1.0) m; the drag (about 20 cm asked) took it along.
  const auto& h = s.at("final_hand_m");
  const Eigen::Vector3d hand(h[0].get<double>(), h[1].get<double>(), h[2].get<double>());
  EXPECT_GT((hand - Eigen::Vector3d(0.0, 0.0, 1.0)).norm(), 0.08) << s.at("final_hand_m");
  const auto& arm = s.at("arm");
  ASSERT_TRUE(arm.is_object()) << s.dump(2);
  ASSERT_EQ(arm.at("joints").size(), 7u);
  for (const auto& j : arm.at("joints")) {
    EXPECT_GT(j.at("angle_deg").get<double>(), j.at("lower_deg").get<double>()) << j.dump();
    EXPECT_LT(j.at("angle_deg").get<double>(), j.at("upper_deg").get<double>()) << j.dump();
    EXPECT_LE(std::abs(j.at("torque_nm").get<double>()), j.at("effort_nm").get<double>()) << j.dump();
  }
  const cv::Mat img = cv::imread((dir_ / "screenshot.png").string(), cv::IMREAD_COLOR);
  ASSERT_FALSE(img.empty());
  int orange = 0;  // the arm's orange links in the 3D view
  for (int y = 0; y < img.rows; y += 2) {
    for (int x = 0; x < img.cols; x += 2) {
      const cv::Vec3b c = img.at<cv::Vec3b>(y, x);
      orange += (c[2] > 120 && c[2] - c[0] > 70 && c[2] - c[1] > 30) ? 1 : 0;
    }
  }
  EXPECT_GT(orange, 500) << "the arm is drawn in the window";
}

TEST_F(StudioSmoke, RecordingPanelKeysRecordAndSaveADemonstrationOfThePress) {
  if (!have("Xvfb")) GTEST_SKIP() << "needs Xvfb";
  const fs::path script = fs::path(TACTUS_TEST_DATA_DIR).parent_path() / "app" / "data" / "record_press.script";
  const fs::path rec_dir = dir_ / "recordings";
  const std::string cmd = with_xvfb() + TACTUS_APP_BIN + " --input-script " + script.string() + " --record-dir " +
                          rec_dir.string() + " --summary " + (dir_ / "summary.json").string() + " > " +
                          (dir_ / "log.txt").string() + " 2>&1";
  ASSERT_EQ(shell(cmd), 0) << "see " << dir_ / "log.txt";
  const auto s = summary();
  const auto& demos = s.at("recording").at("demonstrations");
  ASSERT_EQ(demos.size(), 1u) << s.at("recording").dump(2);
  EXPECT_EQ(s.at("recording").at("take").get<std::string>(), "") << "the take was saved, none left";
  const fs::path demo = rec_dir / "demo_00.jsonl";
  EXPECT_EQ(demos[0].at("file").get<std::string>(), demo.string());
  ASSERT_TRUE(fs::exists(demo));
  EXPECT_FALSE(fs::exists(rec_dir / "take_00.jsonl"));
  const tactus::io::Recording r = tactus::io::read_recording(demo);
  EXPECT_EQ(r.header.source, "person");
  EXPECT_FALSE(r.truncated);
  const PressureSummary p = pressure_summary(r);
  EXPECT_GT(p.frames, 50) << "about 3.5 s at 50 Hz";
  EXPECT_GT(p.with_pressure, p.frames / 2);
  EXPECT_GT(p.max_rise_kpa, 2.0) << "the blade pressed on the table while recording";
  EXPECT_EQ(demos[0].at("frames").get<long long>(), p.frames);
}

TEST_F(StudioSmoke, ATakeSurvivesSigkillOfTheApp) {
  if (!have("Xvfb")) GTEST_SKIP() << "needs Xvfb";
  const fs::path script = fs::path(TACTUS_TEST_DATA_DIR).parent_path() / "app" / "data" / "record_until_killed.script";
  const fs::path rec_dir = dir_ / "recordings", status = dir_ / "status.json", take = rec_dir / "take_00.jsonl";
  const std::string cmd = "(" + with_xvfb() + TACTUS_APP_BIN + " --input-script " + script.string() + " --record-dir " +
                          rec_dir.string() + " --status " + status.string() + " > " + (dir_ / "log.txt").string() +
                          " 2>&1; echo $? > " + (dir_ / "rc.txt").string() + ") &";
  ASSERT_EQ(shell(cmd), 0);
  // Wait (without judging how long it takes) until the take holds 100 frames on disk: 2 s of
  // recording, through the start of the press.
  auto lines_on_disk = [&] {
    std::ifstream in(take);
    long long n = 0;
    for (std::string l; std::getline(in, l);) ++n;
    return n;
  };
  for (int i = 0; i < 6000 && (!fs::exists(status) || lines_on_disk() < 101); ++i) {
    if (fs::exists(dir_ / "rc.txt")) break;  // the app ended by itself: fail below
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_TRUE(fs::exists(status)) << "see " << dir_ / "log.txt";
  const int pid = nlohmann::json::parse(std::ifstream(status)).at("pid").get<int>();
  const long long before = lines_on_disk();
  ASSERT_GE(before, 101) << "see " << dir_ / "log.txt";
  ASSERT_EQ(::kill(pid, SIGKILL), 0);
  for (int i = 0; i < 1500 && !fs::exists(dir_ / "rc.txt"); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  // Everything that was on disk at the kill is readable as a recording (a cut last line is dropped).
  const tactus::io::Recording r = tactus::io::read_recording(take);
  EXPECT_EQ(r.header.source, "person");
  EXPECT_GE(static_cast<long long>(r.frames.size()), before - 1);
  const PressureSummary p = pressure_summary(r);
  EXPECT_GT(p.with_pressure, 0);
}

}  // namespace
