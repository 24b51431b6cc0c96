#include "algorithms/tactile/dtw.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "algorithms/common/rng.hpp"

namespace tactus {
namespace {

std::shared_ptr<const SensorLayout> single_cell() {
  auto layout = std::make_shared<SensorLayout>();
  layout->pads.push_back(PadLayout::grid(1, 1, 0.02, 0.02, 0.0, 0.0));
  return layout;
}

TEST(Dtw, RecurrenceByHand) {
  // s = [1 2; 3 4]: D(1,1) = 4, D(1,0) = 3 + 4 = 7, D(0,1) = 2 + 4 = 6,
  // D(0,0) = 1 + max(7, 6, 4) = 8 along (0,0) -> (1,0) -> (1,1).
  Eigen::Matrix2d s;
  s << 1, 2,
       3, 4;
  EXPECT_DOUBLE_EQ(dtw_similarity(s), 8.0);
  const DtwAlignment a = dtw_align(s);
  EXPECT_DOUBLE_EQ(a.similarity, 8.0);
  EXPECT_EQ(a.path, (std::vector<std::pair<int, int>>{{0, 0}, {1, 0}, {1, 1}}));
  // Window 0: only the diagonal, 1 + 4.
  EXPECT_DOUBLE_EQ(dtw_similarity(s, 0), 5.0);
}

TEST(Dtw, TwoShortTactileSeriesByHand) {
  // One-cell images, so s(i, j) = exp(-(a_i - b_j)^2). A = (0, 1), B = (0, 0, 1):
  //   s = [1    1    e^-1]
  //       [e^-1 e^-1 1   ]
  // D(1,2) = 1, D(1,1) = e^-1 + 1, D(1,0) = 2 e^-1 + 1, D(0,2) = e^-1 + 1,
  // D(0,1) = 1 + max(D(1,1), D(0,2), D(1,2)) = 2 + e^-1,
  // D(0,0) = 1 + max(D(1,0), D(0,1), D(1,1)) = 3 + e^-1 = 3.36787944.
  const auto layout = single_cell();
  const KernelSimilarity k(*layout);
  Eigen::MatrixXd a(1, 2), b(1, 3);
  a << 0, 1;
  b << 0, 0, 1;
  EXPECT_NEAR(dtw_similarity(k, a, b), 3.36787944, 1e-8);
  // The lengths differ by one, so a window of 0 is widened to 1: same value here.
  EXPECT_EQ(effective_window(2, 3, 0), 1);
  EXPECT_NEAR(dtw_similarity(k, a, b, 0), 3.36787944, 1e-8);
  EXPECT_EQ(effective_window(2, 3, -1), -1);
}

// The best sum over every monotone path, by exhaustive recursion (small sizes only).
double best_path(const Eigen::MatrixXd& s, int i, int j, int w) {
  const auto n = static_cast<int>(s.rows()), m = static_cast<int>(s.cols());
  if (i >= n || j >= m || (w >= 0 && std::abs(i - j) > w)) return -INFINITY;
  if (i == n - 1 && j == m - 1) return s(i, j);
  return s(i, j) + std::max({best_path(s, i + 1, j, w), best_path(s, i, j + 1, w), best_path(s, i + 1, j + 1, w)});
}

TEST(Dtw, EqualsExhaustiveSearch) {
  Rng rng(3);
  for (int trial = 0; trial < 30; ++trial) {
    const int n = 2 + trial % 4, m = 2 + (trial / 4) % 4;
    Eigen::MatrixXd s(n, m);
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < m; ++j) s(i, j) = rng.uniform();
    }
    for (int w : {-1, 0, 1, 2}) {
      const int eff = effective_window(n, m, w);
      EXPECT_NEAR(dtw_similarity(s, w), best_path(s, 0, 0, eff), 1e-12) << n << "x" << m << " w " << w;
      const DtwAlignment a = dtw_align(s, w);
      double along = 0.0;
      for (auto [i, j] : a.path) along += s(i, j);
      EXPECT_NEAR(along, a.similarity, 1e-12);
    }
  }
}

TEST(Dtw, MatrixOfSeriesIsSymmetricAndPrefersTheSameAction) {
  // A "push" ramps the cell up, a "pull" ramps it down; stretched copies at other speeds.
  const auto layout = single_cell();
  const KernelSimilarity k(*layout);
  const auto series = [](int frames, double sign) {
    Eigen::MatrixXd f(1, frames);
    for (int t = 0; t < frames; ++t) f(0, t) = sign * 3.0 * t / (frames - 1);
    return f;
  };
  const std::vector<Eigen::MatrixXd> set{series(10, 1), series(14, 1), series(10, -1), series(13, -1)};
  const Eigen::MatrixXd m = dtw_similarity_matrix(k, set, 5);
  EXPECT_EQ(m, m.transpose());
  EXPECT_GT(m(0, 1), m(0, 2));
  EXPECT_GT(m(2, 3), m(2, 1));
  for (int a = 0; a < 4; ++a) {
    for (int b = 0; b < 4; ++b) EXPECT_NEAR(m(a, b), dtw_similarity(k, set[a], set[b], 5), 1e-12 * m(a, b));
  }
  int calls = 0;
  dtw_similarity_matrix(k, set, -1, [&](int done, int total) {
    ++calls;
    EXPECT_EQ(total, 4);
    EXPECT_EQ(done, calls);
  });
  EXPECT_EQ(calls, 4);
}

TEST(Dtw, RejectsEmptySeries) {
  EXPECT_THROW(dtw_similarity(Eigen::MatrixXd(0, 3)), std::invalid_argument);
}

}  // namespace
}  // namespace tactus
