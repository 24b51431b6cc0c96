#pragma once
// k-means clustering (Lloyd's iterations from a k-means++ start), seeded: PHOR's appearance
// codebook (thesis 2.1.1).
//
// Not algorithms/tactile/kmeans (the action phases' k-means): that one keeps the best of several
// restarts, renumbers clusters by first appearance and requires k <= points, while PHOR asks for a
// codebook of 32 from grasps that may have fewer distinct patches (here k shrinks to the distinct
// columns) and its Markov tree pairs features in codebook order. Either serving both would change
// the other's results (PHOR's tables or the phases' labels), so both stay.
#include <Eigen/Core>
#include <vector>

#include "algorithms/common/rng.hpp"

namespace tactus::localization {

struct KMeansResult {
  Eigen::MatrixXd centers;   // dimension x k
  std::vector<int> labels;   // per data column, index of its centre
  int iterations = 0;
};

// Clusters the columns of `data` into min(k, distinct columns) clusters. Every returned cluster
// has at least one member (an emptied cluster is re-seeded with the point farthest from its
// centre). Ties go to the lower centre index. Deterministic for a given rng state.
KMeansResult kmeans(const Eigen::MatrixXd& data, int k, Rng& rng, int max_iterations = 100);

// Index of the nearest centre (ties: lower index).
int nearest_center(const Eigen::MatrixXd& centers, const Eigen::Ref<const Eigen::VectorXd>& x);

}  // namespace tactus::localization
