#include "algorithms/tactile/evaluation.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>

namespace tactus {

namespace {

double pairs(double count) { return count * (count - 1.0) / 2.0; }

}  // namespace

double adjusted_rand_index(const std::vector<int>& a, const std::vector<int>& b) {
  if (a.size() != b.size()) {
    throw std::invalid_argument("adjusted Rand index: " + std::to_string(a.size()) + " and " +
                                std::to_string(b.size()) + " labels");
  }
  std::map<std::pair<int, int>, double> joint;
  std::map<int, double> count_a, count_b;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i] < 0 || b[i] < 0) throw std::invalid_argument("adjusted Rand index: negative label");
    joint[{a[i], b[i]}] += 1.0;
    count_a[a[i]] += 1.0;
    count_b[b[i]] += 1.0;
  }
  double index = 0.0, sum_a = 0.0, sum_b = 0.0;
  for (const auto& [key, c] : joint) index += pairs(c);
  for (const auto& [key, c] : count_a) sum_a += pairs(c);
  for (const auto& [key, c] : count_b) sum_b += pairs(c);
  const double total = pairs(static_cast<double>(a.size()));
  const double expected = total > 0.0 ? sum_a * sum_b / total : 0.0;
  const double maximum = 0.5 * (sum_a + sum_b);
  if (maximum == expected) return 1.0;
  return (index - expected) / (maximum - expected);
}

double leave_one_out_1nn_accuracy(const Eigen::MatrixXd& similarity, const std::vector<int>& classes) {
  const Eigen::Index n = similarity.rows();
  if (similarity.cols() != n || static_cast<Eigen::Index>(classes.size()) != n || n < 2) {
    throw std::invalid_argument("1-NN accuracy: needs a square similarity matrix of >= 2 items and "
                                "a class per item");
  }
  int correct = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    Eigen::Index best = -1;
    for (Eigen::Index j = 0; j < n; ++j) {
      if (j != i && (best < 0 || similarity(i, j) > similarity(i, best))) best = j;
    }
    if (classes[static_cast<std::size_t>(best)] == classes[static_cast<std::size_t>(i)]) ++correct;
  }
  return static_cast<double>(correct) / static_cast<double>(n);
}

Eigen::MatrixXd cosine_normalized(const Eigen::MatrixXd& similarity) {
  if (similarity.rows() != similarity.cols()) {
    throw std::invalid_argument("cosine normalization: matrix is not square");
  }
  const Eigen::VectorXd diag = similarity.diagonal();
  if (!(diag.array() > 0.0).all()) {
    throw std::invalid_argument("cosine normalization: needs a positive diagonal");
  }
  const Eigen::VectorXd inv = diag.cwiseSqrt().cwiseInverse();
  return inv.asDiagonal() * similarity * inv.asDiagonal();
}

}  // namespace tactus
