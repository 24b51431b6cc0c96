// The studio draws shear channels as arrows on the tactile maps (docs/sensors.md): the real `tactus`
// binary on a private Xvfb holds the screwdriver with the triaxial-4x4 sensor and saves a screenshot;
// the arrows' colour (90, 220, 255; app/panels/tactile_panel.cpp) shows where the same sensor with
// its shear channels switched off shows none. The viridis heat map never reaches that colour
// (its blue stays below 0.56).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <string>

#include "tests/app/smoke/shell.hpp"

namespace {

namespace fs = std::filesystem;

using tactus::smoke::have;
using tactus::smoke::kSource;
using tactus::smoke::shell;

// Pixels of the arrow colour, allowing for anti-aliasing and the arrows' alpha (230) over the map.
int arrow_pixels(const cv::Mat& bgr) {
  int n = 0;
  for (int y = 0; y < bgr.rows; ++y) {
    for (int x = 0; x < bgr.cols; ++x) {
      const cv::Vec3b p = bgr.at<cv::Vec3b>(y, x);
      if (p[0] >= 215 && p[1] >= 180 && p[2] <= 140) ++n;
    }
  }
  return n;
}

class ShearArrows : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("tactus_shear_arrows_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }
  // Screenshot after 4 s of the grasp scene with `sensor_line` in [tactile].
  cv::Mat screenshot(const std::string& name, const std::string& sensor_line) const {
    std::ofstream(dir_ / (name + ".toml"))
        << "name = \"" << name << "\"\n[table]\nheight_m = 0.75\n[gripper]\nposition_m = [0, 0, 1.05]\n[tactile]\n"
        << sensor_line << "\n[[object]]\nname = \"screwdriver\"\nin_hand = [5, 0, 0]\n";
    const fs::path shot = dir_ / (name + ".png");
    const std::string cmd = (kSource / "scripts" / "with-xvfb.sh").string() + " " + TACTUS_APP_BIN + " --scene " +
                            (dir_ / (name + ".toml")).string() + " --seconds 4 --screenshot " + shot.string() + " > " +
                            (dir_ / (name + ".log")).string() + " 2>&1";
    EXPECT_EQ(shell(cmd), 0) << "see " << dir_ / (name + ".log");
    return cv::imread(shot.string(), cv::IMREAD_COLOR);
  }
  fs::path dir_;
};

TEST_F(ShearArrows, TheTactilePanelDrawsArrowsForASensorWithShear) {
  if (!have("Xvfb")) GTEST_SKIP() << "needs Xvfb";
  // The triaxial preset without its shear channels: same maps, no arrows.
  std::ifstream in(kSource / "assets" / "sensors" / "triaxial-4x4.toml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto at = text.find("enabled = true");
  ASSERT_NE(at, std::string::npos) << "triaxial-4x4.toml no longer says [shear] enabled = true";
  text.replace(at, 14, "enabled = false");
  std::ofstream(dir_ / "no-shear.toml") << text;

  const cv::Mat with = screenshot("with", "sensor = \"triaxial-4x4\"");
  const cv::Mat without = screenshot("without", "sensor = \"" + (dir_ / "no-shear.toml").string() + "\"");
  ASSERT_FALSE(with.empty());
  ASSERT_FALSE(without.empty());
  const int a = arrow_pixels(with), b = arrow_pixels(without);
  std::cout << "[ measured ] arrow-coloured pixels: " << a << " with shear, " << b << " without\n";
  // The held tool's weight hangs on both pads: at least one arrow of a few pixels' line per pad.
  EXPECT_GT(a, b + 40) << "screenshots in " << dir_;
}

}  // namespace
