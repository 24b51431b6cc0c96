// End-to-end: the real `tactus` binary on a private Xvfb (scripts/with-xvfb.sh), driven by real X mouse events (xdotool,
// scripts/studio-smoke.sh) and by an input script. The gripper is dragged down until the held
// spatula presses on the table; the app's exit summary must show the drag, the contact and the
// tactile signals, and its screenshot must show a scene (not a blank window). Frame rate and
// launch time are in the summary (measured, not asserted).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <set>
#include <string>

namespace {

namespace fs = std::filesystem;

const fs::path kSource = fs::path(TACTUS_TEST_DATA_DIR).parent_path().parent_path();  // tests/data -> repo

int shell(const std::string& cmd) {
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

bool have(const char* program) { return shell(std::string("command -v ") + program + " > /dev/null 2>&1") == 0; }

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
  EXPECT_GE(s.at("key_presses").get<int>(), 2) << "F1 and Escape arrived through X";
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

}  // namespace
