#pragma once
// Similarity of two tactile time series by dynamic time warping (thesis section 3.4): the
// monotone alignment of the two series that maximizes the sum of the kernel similarities of the
// aligned frames. With s(i, j) = K(A_i, B_j) and frames numbered from 0, from the last frames back:
//
//   D(n-1, m-1) = s(n-1, m-1)
//   D(i, j)     = s(i, j) + max(D(i+1, j), D(i, j+1), D(i+1, j+1)),
//
// and the similarity is D(0, 0). A step repeats a frame of one series (one series is slower there)
// or advances both.
//
// Window: a Sakoe-Chiba band of half-width W frames, only cells with |i - j| <= W are used, which
// keeps the warping plausible and the cost at (2W + 1) frames per frame. If the lengths differ
// by more than W the band is widened to |n - m| so that the last cell stays reachable
// (effective_window). W < 0 means no window.
//
// Note: all s are positive, so a longer path scores more; the measure favours series of similar
// length and content. Compare series by the cosine-normalized matrix (evaluation.hpp) when their
// lengths differ.
#include <Eigen/Core>
#include <functional>
#include <utility>
#include <vector>

#include "algorithms/tactile/similarity.hpp"

namespace tactus {

// The half-width actually used for series of n and m frames (-1: no window).
int effective_window(int n, int m, int window_frames);

// D(0, 0) from the n x m frame similarities (entries outside the band are not read).
double dtw_similarity(const Eigen::MatrixXd& frame_similarity, int window_frames = -1);

struct DtwAlignment {
  double similarity = 0.0;
  std::vector<std::pair<int, int>> path;  // aligned (i, j) from (0, 0) to (n-1, m-1)
};
DtwAlignment dtw_align(const Eigen::MatrixXd& frame_similarity, int window_frames = -1);

// DTW similarity of two series given as frames (cells x n and cells x m).
double dtw_similarity(const KernelSimilarity& kernel, const Eigen::MatrixXd& a,
                      const Eigen::MatrixXd& b, int window_frames = -1);

// The symmetric matrix of DTW similarities of every pair of series. `progress`, if given, is
// called after each row with (rows done, rows).
Eigen::MatrixXd dtw_similarity_matrix(const KernelSimilarity& kernel,
                                      const std::vector<Eigen::MatrixXd>& series,
                                      int window_frames = -1,
                                      const std::function<void(int, int)>& progress = {});

}  // namespace tactus
