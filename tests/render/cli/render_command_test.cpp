// tactus-headless render: a PNG of the scene without any display, clear errors for bad input.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace {

struct Outcome {
  int status = -1;
  std::string out, err;
};

std::string take_file(const std::string& path) {
  std::ifstream in(path);
  std::string text((std::istreambuf_iterator<char>(in)), {});
  std::filesystem::remove(path);
  return text;
}

Outcome run(const std::string& args) {
  const std::string base = std::filesystem::temp_directory_path() / ("tactus_render_" + std::to_string(::getpid()));
  const std::string cmd = std::string(TACTUS_HEADLESS_BIN) + " " + args + " > " + base + ".out 2> " + base + ".err";
  const int rc = std::system(cmd.c_str());
  Outcome r;
  r.status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  r.out = take_file(base + ".out");
  r.err = take_file(base + ".err");
  return r;
}

// Pixels of the shipped arm's orange (red well above blue and green).
int orange_pixels(const cv::Mat& bgr) {
  int n = 0;
  for (int y = 0; y < bgr.rows; ++y) {
    for (int x = 0; x < bgr.cols; ++x) {
      const cv::Vec3b p = bgr.at<cv::Vec3b>(y, x);
      n += (p[2] > 120 && p[2] - p[0] > 70 && p[2] - p[1] > 30) ? 1 : 0;
    }
  }
  return n;
}

class RenderCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("tactus_render_test_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
};

TEST_F(RenderCommand, WritesAPngOfTheRequestedSizeThatShowsTheScene) {
  const auto out = dir_ / "scrape.png";
  const Outcome r = run("render --scene scrape --width 320 --height 200 --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const cv::Mat img = cv::imread(out.string(), cv::IMREAD_COLOR);
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(img.cols, 320);
  EXPECT_EQ(img.rows, 200);
  cv::Scalar mean, stddev;
  cv::meanStdDev(img, mean, stddev);
  EXPECT_GT(stddev[0] + stddev[1] + stddev[2], 30.0) << "image is (nearly) one colour";
  // No temporary file left beside it.
  int files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir_)) ++files;
  EXPECT_EQ(files, 1);
}

TEST_F(RenderCommand, AnArmSceneShowsItsArm) {
  const auto arm = dir_ / "arm.png", floating = dir_ / "floating.png";
  const std::string view = " --distance 2.6 --width 480 --height 300 --json --out ";
  const Outcome r = run("render --scene scrape-arm" + view + arm.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("\"arm\":\"lwr4_class_arm\""), std::string::npos) << r.out;
  const Outcome f = run("render --scene scrape" + view + floating.string());
  ASSERT_EQ(f.status, 0) << f.err;
  EXPECT_NE(f.out.find("\"arm\":null"), std::string::npos) << f.out;
  // The same table and gripper; the arm's orange links only where there is an arm.
  const int with_arm = orange_pixels(cv::imread(arm.string(), cv::IMREAD_COLOR));
  const int without = orange_pixels(cv::imread(floating.string(), cv::IMREAD_COLOR));
  EXPECT_GT(with_arm, 400) << "orange pixels of the arm";
  EXPECT_LT(without, 20);
}

TEST_F(RenderCommand, SameSeedGivesTheSameFile) {
  const auto a = dir_ / "a.png", b = dir_ / "b.png";
  ASSERT_EQ(run("render --scene grasp --seconds 0.1 --seed 3 --width 200 --height 120 --out " + a.string()).status, 0);
  ASSERT_EQ(run("render --scene grasp --seconds 0.1 --seed 3 --width 200 --height 120 --out " + b.string()).status, 0);
  std::ifstream fa(a, std::ios::binary), fb(b, std::ios::binary);
  const std::string ba((std::istreambuf_iterator<char>(fa)), {}), bb((std::istreambuf_iterator<char>(fb)), {});
  EXPECT_FALSE(ba.empty());
  EXPECT_EQ(ba, bb);
}

TEST_F(RenderCommand, BadInputExitsWithStatus2AndAClearMessage) {
  const std::string out = (dir_ / "x.png").string();
  Outcome r = run("render --scene nosuch --out " + out);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("nosuch"), std::string::npos) << r.err;

  r = run("render --scene scrape --width 0 --out " + out);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--width"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("16 .. 8192"), std::string::npos) << r.err;

  r = run("render --scene scrape --out " + (dir_ / "x.jpg").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(".png"), std::string::npos) << r.err;

  r = run("render --scene scrape");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--out"), std::string::npos) << r.err;

  r = run("render --scene scrape --out " + (dir_ / "no" / "such" / "dir.png").string());
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir_ / "x.png"));
}

}  // namespace
