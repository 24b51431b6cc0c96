#pragma once
// Splitting a time-ordered series into k contiguous segments of least scatter in a kernel's
// feature space (optimal k-segmentation, solved exactly by dynamic programming):
//
//   minimize sum_s scatter(S_s),  scatter(S) = sum_{i in S} K_ii - (1/|S|) sum_{i,j in S} K_ij,
//
// the within-segment sum of squared distances to the segment mean in feature space. Unlike a
// normalized cut, the criterion does not pay for two segments being alike, so an action whose
// first and last phases look the same (the hand in the air before and after scraping) still
// splits into [first][middle][last]. O(k n^2) with 2-D prefix sums of K.
#include <Eigen/Core>
#include <vector>

namespace tactus {

// Boundaries b_0 = 0 < b_1 < ... < b_k = n (segment s is frames b_s .. b_{s+1} - 1), each segment at
// least `min_length` frames. Throws std::invalid_argument unless K is square and finite and
// 1 <= k, k * min_length <= n.
std::vector<int> kernel_k_segments(const Eigen::MatrixXd& kernel, int k, int min_length = 1);

// The scatter of frames [first, end) under `kernel`.
double segment_scatter(const Eigen::MatrixXd& kernel, int first, int end);

}  // namespace tactus
