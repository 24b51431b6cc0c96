#pragma once
// k-means clustering (Lloyd's iterations from a k-means++ start), seeded: PHOR's appearance
// codebook (thesis 2.1.1).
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
