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
  std::string err;
};

Outcome run(const std::string& args) {
  const std::string err_file = std::filesystem::temp_directory_path() / ("tactus_render_err_" + std::to_string(::getpid()));
  const std::string cmd = std::string(TACTUS_HEADLESS_BIN) + " " + args + " > /dev/null 2> " + err_file;
  const int rc = std::system(cmd.c_str());
  Outcome r;
  r.status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  std::ifstream in(err_file);
  r.err.assign(std::istreambuf_iterator<char>(in), {});
  std::filesystem::remove(err_file);
  return r;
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
