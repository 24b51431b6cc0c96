#pragma once
// Splitting a time-ordered series into k contiguous segments by the normalized cut criterion
// that spectral clustering relaxes (Shi and Malik): with affinity W over the frames,
//
//   Ncut(A_1 .. A_k) = sum_s cut(A_s, rest) / vol(A_s) = sum_s (1 - assoc(A_s, A_s) / vol(A_s)),
//
// assoc(A, A) = sum_{i, j in A} W_ij, vol(A) = sum_{i in A} sum_j W_ij. Restricted to contiguous
// segments it is solved exactly by dynamic programming, O(k n^2) with prefix sums.
//
// Why: an action's phases are intervals of time, but two phases can look alike -- in scraping,
// moving down and moving back up are both "in the air" -- so clustering the images alone may give
// them one label. Contiguity separates them: they are two segments with the scraping between.
#include <Eigen/Core>
#include <vector>

namespace tactus {

// Frame indices b_0 = 0 < b_1 < ... < b_k = n: segment s is frames b_s .. b_{s+1} - 1. Ties
// between equal cuts are broken the same way every time. Throws std::invalid_argument unless 1 <= k <= n and W
// is square and finite.
std::vector<int> contiguous_ncut_segments(const Eigen::MatrixXd& affinity, int k);

// The Ncut value of a contiguous segmentation given by its boundaries (as returned above).
double contiguous_ncut_value(const Eigen::MatrixXd& affinity, const std::vector<int>& boundaries);

}  // namespace tactus
