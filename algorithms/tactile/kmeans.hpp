#pragma once
// k-means clustering of points (the rows of a matrix) by Lloyd's iterations from k-means++ seeds
// (Arthur and Vassilvitskii 2007), restarted several times; the partition with the smallest sum
// of squared distances wins. All randomness comes from the Rng passed in.
#include <Eigen/Core>
#include <vector>

#include "algorithms/common/rng.hpp"

namespace tactus {

struct KMeansOptions {
  int restarts = 10;         // independent seedings; the best partition is kept
  int max_iterations = 300;  // Lloyd iterations per restart (stops earlier when labels settle)
};

struct KMeansResult {
  std::vector<int> labels;  // per point, 0 .. k-1, numbered by first appearance (point 0 has 0)
  Eigen::MatrixXd centers;  // k x dim, row c is the centre of label c
  double inertia = 0.0;     // sum of squared distances of the points to their centres
};

// Throws std::invalid_argument unless 1 <= k <= points.rows() and the points are finite.
KMeansResult kmeans(const Eigen::MatrixXd& points, int k, Rng& rng, const KMeansOptions& options = {});

// Renumbers labels by first appearance (0 for the cluster of element 0, 1 for the next new one,
// ...), so that equal partitions have equal label vectors.
std::vector<int> canonical_labels(const std::vector<int>& labels);

}  // namespace tactus
