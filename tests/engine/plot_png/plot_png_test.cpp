#include "engine/io/plot_png.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <filesystem>
#include <limits>

#include "algorithms/common/error.hpp"
#include "engine/io/atomic_file.hpp"

namespace tactus::io {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

cv::Mat decode(const std::string& png) {
  const std::vector<uchar> buf(png.begin(), png.end());
  return cv::imdecode(buf, cv::IMREAD_COLOR);
}

bool near_colour(const cv::Vec3b& p, const cv::Scalar& c, int tol) {
  for (int k = 0; k < 3; ++k) {
    if (std::abs(p[k] - static_cast<int>(c[k])) > tol) return false;
  }
  return true;
}

// Pixels of colour c (within tol) in the square of half-size r around (x, y).
int count_colour(const cv::Mat& img, double x, double y, int r, const cv::Scalar& c, int tol = 40) {
  int n = 0;
  const int cx = static_cast<int>(std::lround(x)), cy = static_cast<int>(std::lround(y));
  for (int yy = cy - r; yy <= cy + r; ++yy) {
    for (int xx = cx - r; xx <= cx + r; ++xx) {
      if (xx < 0 || yy < 0 || xx >= img.cols || yy >= img.rows) continue;
      n += near_colour(img.at<cv::Vec3b>(yy, xx), c, tol);
    }
  }
  return n;
}

cv::Vec3b colour_map_end(int cmap, int index) {
  cv::Mat one(1, 1, CV_8UC1, cv::Scalar(index)), out;
  cv::applyColorMap(one, out, cmap);
  return out.at<cv::Vec3b>(0, 0);
}

std::filesystem::path fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / ("tactus_plot_png_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(PlotPng, ImageHasRequestedSize) {
  for (const auto& [w, h, rows, cols] : std::vector<std::tuple<int, int, int, int>>{
           {640, 480, 1, 1}, {333, 211, 1, 1}, {900, 700, 2, 2}, {32, 32, 1, 1}, {1200, 300, 1, 3}}) {
    Figure fig(w, h, rows, cols);
    for (int p = 0; p < fig.panels(); ++p) {
      fig.line_plot(p, {.title = "t", .x_label = "x", .y_label = "y"}, {{.x = {0, 1, 2}, .y = {1, 3, 2}, .label = "s"}});
    }
    const cv::Mat img = decode(fig.png());
    ASSERT_FALSE(img.empty());
    EXPECT_EQ(img.cols, w);
    EXPECT_EQ(img.rows, h);
    EXPECT_EQ(img.type(), CV_8UC3);
  }
}

TEST(PlotPng, DiagonalLineLiesOnTheDiagonalOfThePlotArea) {
  Figure fig(400, 300);
  fig.line_plot(0, {.x_range = std::pair{0.0, 1.0}, .y_range = std::pair{0.0, 1.0}},
                {{.x = {0, 1}, .y = {0, 1}}});
  const cv::Mat img = decode(fig.png());
  const cv::Rect a = fig.plot_area(0);
  ASSERT_GT(a.width, 200);
  ASSERT_GT(a.height, 150);
  ASSERT_TRUE((a & cv::Rect(0, 0, 400, 300)) == a);
  const cv::Scalar c = palette_colour(0);
  for (double t = 0.05; t < 0.96; t += 0.05) {
    const double x = a.x + t * (a.width - 1), y = a.y + (1 - t) * (a.height - 1);
    EXPECT_GT(count_colour(img, x, y, 2, c), 0) << "t = " << t;
  }
  // The opposite corners (top-left, bottom-right) stay free of the series colour.
  EXPECT_EQ(count_colour(img, a.x + 0.15 * a.width, a.y + 0.15 * a.height, 12, c, 80), 0);
  EXPECT_EQ(count_colour(img, a.x + 0.85 * a.width, a.y + 0.85 * a.height, 12, c, 80), 0);
}

TEST(PlotPng, AutomaticRangesMapDataInsideThePlotArea) {
  Figure fig(400, 300);
  fig.line_plot(0, {}, {{.x = {0, 1}, .y = {0, 1}, .label = "y = x"}});
  const cv::Mat img = decode(fig.png());
  const cv::Rect a = fig.plot_area(0);
  const cv::Point2d p0 = fig.to_pixel(0, 0, 0), p1 = fig.to_pixel(0, 1, 1);
  // x fits the data exactly (a line, no markers); y has room above and below; y grows upwards.
  EXPECT_NEAR(p0.x, a.x - 0.5, 1e-9);
  EXPECT_NEAR(p1.x, a.x + a.width - 0.5, 1e-9);
  EXPECT_LT(p0.y, a.y + a.height - 5);
  EXPECT_GT(p1.y, a.y + 5);
  EXPECT_LT(p1.y, p0.y);
  const cv::Scalar c = palette_colour(0);
  for (double t = 0.1; t < 0.91; t += 0.1) {
    const cv::Point2d p = fig.to_pixel(0, t, t);
    EXPECT_GT(count_colour(img, p.x, p.y, 2, c), 0) << "t = " << t;
  }
}

// Top and bottom rows (within [y0, y1]) holding the colour near column x.
std::pair<int, int> vertical_extent(const cv::Mat& img, double x, const cv::Scalar& c, int y0, int y1) {
  int top = -1, bottom = -1;
  const int xi = static_cast<int>(std::lround(x));
  for (int y = y0; y <= y1; ++y) {
    bool hit = false;
    for (int xx = xi - 1; xx <= xi + 1; ++xx) hit = hit || near_colour(img.at<cv::Vec3b>(y, xx), c, 60);
    if (hit) {
      if (top < 0) top = y;
      bottom = y;
    }
  }
  return {top, bottom};
}

TEST(PlotPng, ErrorBarsSpanTheRightNumberOfPixels) {
  Figure fig(400, 400);
  fig.line_plot(0, {.x_range = std::pair{0.0, 1.0}, .y_range = std::pair{0.0, 10.0}},
                {{.x = {0.5}, .y = {5.0}, .y_err = {2.0}, .line = false, .thickness = 3}});
  const cv::Mat img = decode(fig.png());
  const cv::Rect a = fig.plot_area(0);
  const double x = a.x - 0.5 + 0.5 * a.width;
  const double expect_top = a.y - 0.5 + 0.3 * a.height, expect_bottom = a.y - 0.5 + 0.7 * a.height;
  const auto [top, bottom] = vertical_extent(img, x, palette_colour(0), a.y, a.y + a.height - 1);
  ASSERT_GE(top, 0);
  EXPECT_NEAR(top, expect_top, 2.5);
  EXPECT_NEAR(bottom, expect_bottom, 2.5);
  // Caps: horizontal ticks at both ends, wider than the bar.
  const cv::Scalar c = palette_colour(0);
  EXPECT_GT(count_colour(img, x + 5, expect_top, 1, c, 60), 0);
  EXPECT_GT(count_colour(img, x - 5, expect_bottom, 1, c, 60), 0);
  EXPECT_EQ(count_colour(img, x + 5, 0.5 * (expect_top + expect_bottom), 1, c, 60), 0);
}

TEST(PlotPng, AutomaticRangeIncludesErrorBars) {
  Figure fig(400, 400);
  fig.line_plot(0, {}, {{.x = {0, 1, 2}, .y = {5, 5.5, 5}, .y_err = {2, 0.5, 3}, .markers = true}});
  const cv::Mat img = decode(fig.png());
  const cv::Rect a = fig.plot_area(0);
  const cv::Point2d lo = fig.to_pixel(0, 2, 5 - 3), hi = fig.to_pixel(0, 2, 5 + 3);
  EXPECT_GT(lo.y, a.y);
  EXPECT_LT(lo.y, a.y + a.height - 1);
  EXPECT_GT(hi.y, a.y);
  EXPECT_LT(hi.y, a.y + a.height - 1);
  const auto [top, bottom] = vertical_extent(img, lo.x, palette_colour(0), a.y, a.y + a.height - 1);
  EXPECT_NEAR(top, hi.y, 2.5);
  EXPECT_NEAR(bottom, lo.y, 2.5);
}

TEST(PlotPng, HeatMapPutsTheHotCellWhereItBelongs) {
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(4, 6);  // 4 rows, 6 columns
  m(1, 4) = 1.0;
  Figure fig(520, 400);
  fig.heat_map(0, {.title = "one hot cell"}, m, {}, "value");
  const cv::Mat img = decode(fig.png());
  const cv::Rect a = fig.plot_area(0);
  const cv::Vec3b hot = colour_map_end(cv::COLORMAP_VIRIDIS, 255), cold = colour_map_end(cv::COLORMAP_VIRIDIS, 0);
  // Bounding box of the hot pixels inside the plot area: row 1 of 4 (row 0 on top), column 4 of 6.
  int x0 = a.x + a.width, x1 = -1, y0 = a.y + a.height, y1 = -1, n_cold = 0;
  for (int y = a.y; y < a.y + a.height; ++y) {
    for (int x = a.x; x < a.x + a.width; ++x) {
      const cv::Vec3b p = img.at<cv::Vec3b>(y, x);
      if (near_colour(p, cv::Scalar(hot[0], hot[1], hot[2]), 3)) {
        x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
      }
      n_cold += near_colour(p, cv::Scalar(cold[0], cold[1], cold[2]), 3);
    }
  }
  ASSERT_GE(x1, 0) << "no hot pixel in the plot area";
  const double cw = a.width / 6.0, ch = a.height / 4.0;
  EXPECT_NEAR(x0, a.x + 4 * cw, 1.5);
  EXPECT_NEAR(x1 + 1, a.x + 5 * cw, 1.5);
  EXPECT_NEAR(y0, a.y + 1 * ch, 1.5);
  EXPECT_NEAR(y1 + 1, a.y + 2 * ch, 1.5);
  EXPECT_NEAR(n_cold, a.area() * 23.0 / 24.0, a.area() * 0.02);
  // to_pixel agrees (column = x, row = y).
  const cv::Point2d c = fig.to_pixel(0, 4, 1);
  EXPECT_NEAR(c.x, 0.5 * (x0 + x1), 1.0);
  EXPECT_NEAR(c.y, 0.5 * (y0 + y1), 1.0);
  // The colour bar to the right holds the hot colour at its top.
  EXPECT_GT(count_colour(img, a.x + a.width + 20, a.y + 1, 1, cv::Scalar(hot[0], hot[1], hot[2]), 6), 0);
}

TEST(PlotPng, OneByOneMatrixAndConstantMatrix) {
  Figure fig(300, 300, 1, 2);
  fig.heat_map(0, {}, Eigen::MatrixXd::Constant(1, 1, 7.0));
  fig.heat_map(1, {}, Eigen::MatrixXd::Constant(5, 5, 0.0));
  const cv::Mat img = decode(fig.png());
  ASSERT_EQ(img.cols, 300);
  const cv::Vec3b mid = colour_map_end(cv::COLORMAP_VIRIDIS, 128);
  for (int p = 0; p < 2; ++p) {
    const cv::Rect a = fig.plot_area(p);
    ASSERT_GT(a.area(), 0);
    const cv::Point2d c(a.x + a.width / 2.0, a.y + a.height / 2.0);
    EXPECT_TRUE(near_colour(img.at<cv::Vec3b>(cv::Point(c)), cv::Scalar(mid[0], mid[1], mid[2]), 3)) << p;
  }
}

TEST(PlotPng, ConstantSeriesIsDrawnAcrossTheMiddle) {
  Figure fig(400, 300);
  fig.line_plot(0, {}, {{.y = std::vector<double>(10, 3.0)}});
  const cv::Mat img = decode(fig.png());
  ASSERT_FALSE(img.empty());
  const cv::Rect a = fig.plot_area(0);
  EXPECT_GT(count_colour(img, a.x + a.width / 2.0, a.y + a.height / 2.0, 2, palette_colour(0)), 0);
}

TEST(PlotPng, NonFiniteValuesAreSkipped) {
  Figure fig(500, 300);
  fig.line_plot(0, {.x_range = std::pair{0.0, 4.0}, .y_range = std::pair{0.0, 4.0}},
                {{.x = {0, 1, 2, 3, 4}, .y = {0, 1, kNaN, 3, 4}}});
  const cv::Mat img = decode(fig.png());
  const cv::Scalar c = palette_colour(0);
  // Drawn from 0 to 1 and from 3 to 4, nothing in between.
  const cv::Point2d p05 = fig.to_pixel(0, 0.5, 0.5), p35 = fig.to_pixel(0, 3.5, 3.5);
  EXPECT_GT(count_colour(img, p05.x, p05.y, 2, c), 0);
  EXPECT_GT(count_colour(img, p35.x, p35.y, 2, c), 0);
  const cv::Rect a = fig.plot_area(0);
  const int x2 = static_cast<int>(std::lround(fig.to_pixel(0, 2, 0).x));
  int hits = 0;
  for (int y = a.y; y < a.y + a.height; ++y) hits += count_colour(img, x2, y, 0, c, 80);
  EXPECT_EQ(hits, 0);
}

TEST(PlotPng, EdgeCasesGiveValidPngs) {
  Figure fig(900, 700, 3, 3);
  fig.line_plot(0, {.title = "empty"}, {});
  fig.line_plot(1, {.title = "empty series"}, {{.label = "none"}});
  fig.line_plot(2, {.title = "one point"}, {{.x = {2.0}, .y = {5.0}, .label = "p"}});
  fig.line_plot(3, {.title = "nan/inf"}, {{.x = {0, 1, 2, 3, kNaN, 5}, .y = {kInf, 1, -kInf, kNaN, 2, 1e308},
                                          .y_err = {1, kNaN, kInf, 1, 1, 1}, .markers = true, .dashed = true}});
  fig.line_plot(4, {.title = "all nan"}, {{.y = {kNaN, kNaN}}});
  fig.heat_map(5, {.title = "nan cells"}, (Eigen::MatrixXd(2, 2) << kNaN, 1, kInf, 2).finished());
  fig.heat_map(6, {.title = "all nan"}, Eigen::MatrixXd::Constant(3, 3, kNaN), std::pair{1.0, 1.0});
  fig.label_strip(7, {.title = "strip"}, {0, kNaN, 2, 1}, {0, 1, -1, 2}, {"a"});
  fig.line_plot(8, {.x_range = std::pair{5.0, 5.0}, .y_range = std::pair{1.0, -1.0}},
                {{.x = {1e-300, 2e-300}, .y = {1e300, -1e300}}});
  const cv::Mat img = decode(fig.png());
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(img.cols, 900);
  EXPECT_EQ(img.rows, 700);
  // Blank panels and panels never drawn.
  Figure blank(200, 100, 2, 2);
  blank.heat_map(0, {}, Eigen::MatrixXd(0, 0));
  EXPECT_FALSE(decode(blank.png()).empty());
  EXPECT_TRUE(blank.plot_area(3).empty());
}

TEST(PlotPng, MisuseThrows) {
  EXPECT_THROW(Figure(10, 10), std::invalid_argument);
  EXPECT_THROW(Figure(100, 100, 0, 1), std::invalid_argument);
  EXPECT_THROW(Figure(100, 100, std::vector<double>{1, -1}), std::invalid_argument);
  Figure fig(100, 100, 1, 2);
  EXPECT_THROW(fig.line_plot(2, {}, {}), std::invalid_argument);
  EXPECT_THROW(fig.line_plot(0, {}, {{.x = {1, 2}, .y = {1}}}), std::invalid_argument);
  EXPECT_THROW(fig.line_plot(0, {}, {{.y = {1, 2}, .y_err = {1}}}), std::invalid_argument);
  EXPECT_THROW(fig.label_strip(0, {}, {1, 2}, {0}), std::invalid_argument);
  EXPECT_THROW(fig.heat_map(0, {}, Eigen::MatrixXd::Zero(2, 2), {}, "", 99), std::invalid_argument);
}

TEST(PlotPng, SameInputGivesIdenticalBytes) {
  auto make = [] {
    Figure fig(640, 480, std::vector<double>{3, 1});
    Eigen::MatrixXd m(20, 20);
    for (int i = 0; i < 20; ++i) {
      for (int j = 0; j < 20; ++j) m(i, j) = std::cos(0.3 * (i - j));
    }
    fig.heat_map(0, {.title = "S"}, m, {}, "k");
    std::vector<double> t;
    std::vector<int> l;
    for (int i = 0; i < 20; ++i) t.push_back(i), l.push_back(i / 7);
    fig.label_strip(1, {.x_label = "t"}, t, l, {"a", "b", "c"});
    return fig;
  };
  const Figure a = make();
  const std::string bytes = a.png();
  EXPECT_EQ(bytes, a.png());
  EXPECT_EQ(bytes, make().png());
  Figure lines(400, 300);
  lines.line_plot(0, {.title = "x"}, {{.y = {1, 2, 3}, .y_err = {0.1, 0.2, 0.3}, .label = "a", .dashed = true}});
  EXPECT_EQ(lines.png(), lines.png());
}

TEST(PlotPng, SaveIsAtomic) {
  const auto dir = fresh_dir("save");
  Figure fig(320, 240);
  fig.line_plot(0, {.title = "saved"}, {{.y = {1, 4, 2}}});
  fig.save(dir / "fig.png");
  fig.save(dir / "fig.png");  // overwrite
  std::vector<std::filesystem::path> entries;
  for (const auto& e : std::filesystem::directory_iterator(dir)) entries.push_back(e.path().filename());
  ASSERT_EQ(entries.size(), 1u);
  EXPECT_EQ(entries[0], "fig.png");
  EXPECT_EQ(read_file(dir / "fig.png"), fig.png());
  EXPECT_THROW(fig.save(dir / "missing" / "fig.png"), InputError);
}

TEST(PlotPng, TicksAreOneTwoFiveSteps) {
  auto values = [](double lo, double hi, int n) {
    std::vector<double> v;
    for (const auto& t : axis_ticks(lo, hi, n)) v.push_back(t.first);
    return v;
  };
  auto labels = [](double lo, double hi, int n) {
    std::vector<std::string> v;
    for (const auto& t : axis_ticks(lo, hi, n)) v.push_back(t.second);
    return v;
  };
  EXPECT_EQ(labels(0, 1, 5), (std::vector<std::string>{"0.0", "0.2", "0.4", "0.6", "0.8", "1.0"}));
  EXPECT_EQ(labels(-0.5, 299.5, 6), (std::vector<std::string>{"0", "50", "100", "150", "200", "250"}));
  EXPECT_EQ(labels(-1.2, 1.3, 5), (std::vector<std::string>{"-1.0", "-0.5", "0.0", "0.5", "1.0"}));
  EXPECT_EQ(labels(0.0012, 0.0031, 4), (std::vector<std::string>{"0.0015", "0.0020", "0.0025", "0.0030"}));
  EXPECT_EQ(values(0, 20, 10), (std::vector<double>{0, 2, 4, 6, 8, 10, 12, 14, 16, 18, 20}));
  for (const auto& [lo, hi] : std::vector<std::pair<double, double>>{{3, 3}, {0, 0}, {kNaN, 1}, {5, -5}}) {
    const auto t = axis_ticks(lo, hi, 5);
    EXPECT_GE(t.size(), 2u) << lo << " " << hi;
  }
}

}  // namespace
}  // namespace tactus::io
