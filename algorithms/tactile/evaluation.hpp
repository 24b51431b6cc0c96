#pragma once
// Measures of how well an analysis recovers known structure: agreement of a clustering with true
// classes, and nearest-neighbour classification from a similarity matrix.
#include <Eigen/Core>
#include <vector>

namespace tactus {

// Adjusted Rand index of two labelings of the same items (Hubert and Arabie 1985): 1 for equal
// partitions (whatever the label numbers), about 0 for independent ones, negative below chance.
// Returns 1 when both labelings are trivial in the same way (all one cluster, or all singletons).
// Throws std::invalid_argument on different lengths or negative labels.
double adjusted_rand_index(const std::vector<int>& a, const std::vector<int>& b);

// Leave-one-out 1-nearest-neighbour accuracy: item i takes the class of the other item j with the
// largest similarity(i, j) (the lowest j on ties). Needs at least 2 items.
double leave_one_out_1nn_accuracy(const Eigen::MatrixXd& similarity, const std::vector<int>& classes);

// similarity(i, j) / sqrt(similarity(i, i) similarity(j, j)): 1 on the diagonal, so that long
// series (larger DTW sums) do not look more similar to everything. Needs a positive diagonal.
Eigen::MatrixXd cosine_normalized(const Eigen::MatrixXd& similarity);

}  // namespace tactus
