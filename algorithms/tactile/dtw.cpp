#include "algorithms/tactile/dtw.hpp"

#include <algorithm>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <string>

namespace tactus {

int effective_window(int n, int m, int window_frames) {
  if (window_frames < 0) return -1;
  return std::max(window_frames, std::abs(n - m));
}

namespace {

constexpr double kNone = -std::numeric_limits<double>::infinity();

// The table D of the recurrence; cells outside the band stay -infinity.
Eigen::MatrixXd dtw_table(const Eigen::MatrixXd& s, int window_frames) {
  const auto n = static_cast<int>(s.rows()), m = static_cast<int>(s.cols());
  if (n == 0 || m == 0) throw std::invalid_argument("dtw: empty series");
  const int w = effective_window(n, m, window_frames);
  Eigen::MatrixXd d = Eigen::MatrixXd::Constant(n + 1, m + 1, kNone);  // row n, column m: border
  for (int i = n - 1; i >= 0; --i) {
    const int j0 = w < 0 ? 0 : std::max(0, i - w);
    const int j1 = w < 0 ? m - 1 : std::min(m - 1, i + w);
    for (int j = j1; j >= j0; --j) {
      if (i == n - 1 && j == m - 1) {
        d(i, j) = s(i, j);
        continue;
      }
      const double next = std::max({d(i + 1, j), d(i, j + 1), d(i + 1, j + 1)});
      d(i, j) = next == kNone ? kNone : s(i, j) + next;
    }
  }
  return d;
}

}  // namespace

double dtw_similarity(const Eigen::MatrixXd& frame_similarity, int window_frames) {
  return dtw_table(frame_similarity, window_frames)(0, 0);
}

DtwAlignment dtw_align(const Eigen::MatrixXd& frame_similarity, int window_frames) {
  const Eigen::MatrixXd d = dtw_table(frame_similarity, window_frames);
  const auto n = static_cast<int>(frame_similarity.rows());
  const auto m = static_cast<int>(frame_similarity.cols());
  DtwAlignment out;
  out.similarity = d(0, 0);
  int i = 0, j = 0;
  out.path.emplace_back(0, 0);
  while (i != n - 1 || j != m - 1) {
    // Follow the best successor; on ties prefer the diagonal, then advancing i.
    const double diag = d(i + 1, j + 1), down = d(i + 1, j), right = d(i, j + 1);
    if (diag >= down && diag >= right) {
      ++i;
      ++j;
    } else if (down >= right) {
      ++i;
    } else {
      ++j;
    }
    out.path.emplace_back(i, j);
  }
  return out;
}

double dtw_similarity(const KernelSimilarity& kernel, const Eigen::MatrixXd& a,
                      const Eigen::MatrixXd& b, int window_frames) {
  const int w = effective_window(static_cast<int>(a.cols()), static_cast<int>(b.cols()), window_frames);
  return dtw_similarity(kernel.cross(a, b, w), window_frames);
}

Eigen::MatrixXd dtw_similarity_matrix(const KernelSimilarity& kernel,
                                      const std::vector<Eigen::MatrixXd>& series, int window_frames,
                                      const std::function<void(int, int)>& progress) {
  const auto count = static_cast<int>(series.size());
  Eigen::MatrixXd out(count, count);
  for (int a = 0; a < count; ++a) {
    for (int b = a; b < count; ++b) {
      out(a, b) = dtw_similarity(kernel, series[static_cast<std::size_t>(a)],
                                 series[static_cast<std::size_t>(b)], window_frames);
      out(b, a) = out(a, b);
    }
    if (progress) progress(a + 1, count);
  }
  return out;
}

}  // namespace tactus
