// Example figures in the style of the thesis's: written to $TACTUS_PLOTS_DIR when set (e.g.
// TACTUS_PLOTS_DIR=/tmp/plots), else to a temporary folder; each must decode at its size.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <random>

#include "engine/io/plot_png.hpp"

namespace tactus::io {
namespace {

std::filesystem::path out_dir() {
  const char* env = std::getenv("TACTUS_PLOTS_DIR");
  std::filesystem::path dir = env && *env ? std::filesystem::path(env)
                                          : std::filesystem::path(::testing::TempDir()) / "tactus_plot_demo";
  std::filesystem::create_directories(dir);
  return dir;
}

void save_and_check(const Figure& fig, const std::string& name, int w, int h) {
  const auto path = out_dir() / name;
  fig.save(path);
  const cv::Mat img = cv::imread(path.string(), cv::IMREAD_COLOR);
  ASSERT_FALSE(img.empty()) << path;
  EXPECT_EQ(img.cols, w);
  EXPECT_EQ(img.rows, h);
}

// Phase of sample i of a 300-sample demonstration: approach, press, slide, release.
int phase_of(int i) { return i < 60 ? 0 : i < 120 ? 1 : i < 250 ? 2 : 3; }

TEST(PlotDemo, TrajectoriesDesiredVersusSensed) {
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 0.04);
  std::vector<double> t, desired, sensed, pc2d, pc2s;
  for (int i = 0; i <= 200; ++i) {
    const double s = i * 0.02;
    t.push_back(s);
    desired.push_back(std::tanh(2 * (s - 1)) + 0.3 * std::sin(2 * s));
    sensed.push_back(desired.back() * 0.92 + noise(rng) - 0.05);
    pc2d.push_back(0.4 * std::cos(1.5 * s));
    pc2s.push_back(i >= 90 && i < 96 ? NAN : 0.4 * std::cos(1.5 * s - 0.2) + noise(rng));  // a dropout
  }
  Figure fig(900, 560, 2, 1);
  fig.line_plot(0, {.title = "Tactile principal component 1", .y_label = "PC 1"},
                {{.x = t, .y = desired, .label = "desired"}, {.x = t, .y = sensed, .label = "sensed", .dashed = true}});
  fig.line_plot(1, {.title = "Tactile principal component 2", .x_label = "time [s]", .y_label = "PC 2",
                    .legend_corner = Corner::bottom_right},
                {{.x = t, .y = pc2d, .label = "desired"}, {.x = t, .y = pc2s, .label = "sensed", .dashed = true}});
  save_and_check(fig, "trajectories.png", 900, 560);
}

TEST(PlotDemo, RewardPerPolicyUpdateWithStandardErrors) {
  std::vector<double> k, r1, e1, r2, e2;
  for (int i = 0; i <= 15; ++i) {
    k.push_back(i);
    r1.push_back(-80 * std::exp(-0.3 * i) - 12);
    e1.push_back(10 * std::exp(-0.15 * i) + 1.5);
    r2.push_back(-60 * std::exp(-0.2 * i) - 20);
    e2.push_back(8 * std::exp(-0.1 * i) + 2);
  }
  Figure fig(700, 450);
  fig.line_plot(0, {.title = "Mean reward per policy update", .x_label = "policy update",
                    .y_label = "mean reward", .legend_corner = Corner::bottom_right},
                {{.x = k, .y = r1, .y_err = e1, .label = "push", .markers = true},
                 {.x = k, .y = r2, .y_err = e2, .label = "scrape", .markers = true, .dashed = true}});
  save_and_check(fig, "reward.png", 700, 450);
}

TEST(PlotDemo, SimilarityMatrixWithPhaseStrip) {
  const int n = 300;
  std::vector<double> t;
  std::vector<int> labels;
  Eigen::MatrixXd s(n, n);
  for (int i = 0; i < n; ++i) {
    t.push_back(i * 0.02);
    labels.push_back(phase_of(i));
  }
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const double same = phase_of(i) == phase_of(j) ? 1.0 : 0.25;
      s(i, j) = same * std::exp(-std::pow((i - j) / 120.0, 2));
    }
  }
  Figure fig(620, 700, std::vector<double>{6, 1});
  fig.heat_map(0, {.title = "Kernel similarity of tactile frames", .x_label = "frame", .y_label = "frame"}, s,
               std::pair{0.0, 1.0}, "similarity");
  fig.label_strip(1, {.x_label = "time [s]", .y_label = "phase"}, t, labels,
                  {"approach", "press", "slide", "release"});
  save_and_check(fig, "similarity.png", 620, 700);
}

TEST(PlotDemo, DtwSimilarityMatrix) {
  const int n = 60;
  Eigen::MatrixXd s(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) s(i, j) = 1.0 / (1.0 + 0.05 * std::abs((i % 20) - (j % 20)) + 0.01 * std::abs(i - j));
  }
  Figure fig(560, 500);
  fig.heat_map(0, {.title = "DTW similarity of 60 demonstrations", .x_label = "demonstration",
                   .y_label = "demonstration"},
               s, {}, "1 / (1 + d)", cv::COLORMAP_INFERNO);
  save_and_check(fig, "dtw.png", 560, 500);
}

TEST(PlotDemo, PadCoefficientMaps) {
  Figure fig(760, 340, 1, 2);
  for (int pad = 0; pad < 2; ++pad) {
    Eigen::MatrixXd c(8, 8);
    for (int r = 0; r < 8; ++r) {
      for (int k = 0; k < 8; ++k) c(r, k) = std::sin(0.6 * r + (pad ? 0.4 : -0.3) * k) * (pad ? 0.8 : 1.0);
    }
    fig.heat_map(pad, {.title = pad ? "PC 1 weights, pad 1" : "PC 1 weights, pad 0", .x_label = "column",
                       .y_label = "row"},
                 c, std::pair{-1.0, 1.0}, "weight");
  }
  save_and_check(fig, "pad_coefficients.png", 760, 340);
}

TEST(PlotDemo, EdgeCases) {
  Figure fig(900, 520, 2, 3);
  fig.line_plot(0, {.title = "empty"}, {});
  fig.line_plot(1, {.title = "single point"}, {{.x = {1.0}, .y = {2.0}, .y_err = {0.5}, .label = "one"}});
  fig.line_plot(2, {.title = "constant"}, {{.y = std::vector<double>(20, 3.0), .label = "3"}});
  fig.line_plot(3, {.title = "NaN gap, inf skipped"},
                {{.y = {0, 1, NAN, 3, 4, INFINITY, 2, 1}, .label = "y", .markers = true}});
  fig.heat_map(4, {.title = "1 x 1"}, Eigen::MatrixXd::Constant(1, 1, 4.0));
  fig.heat_map(5, {.title = "NaN cell"}, (Eigen::MatrixXd(2, 3) << 1, NAN, 3, 4, 5, 6).finished(), {}, "v");
  save_and_check(fig, "edge_cases.png", 900, 520);
}

}  // namespace
}  // namespace tactus::io
