#include "algorithms/tactile/affinity.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace tactus {

AffinityKind affinity_kind_from_name(const std::string& name) {
  if (name == "local-scaling") return AffinityKind::kLocalScaling;
  if (name == "kernel") return AffinityKind::kRawKernel;
  throw std::invalid_argument("affinity '" + name + "' is not known; choose local-scaling|kernel");
}

std::string affinity_kind_name(AffinityKind kind) {
  return kind == AffinityKind::kRawKernel ? "kernel" : "local-scaling";
}

namespace {

void check_square(const Eigen::MatrixXd& s) {
  if (s.rows() != s.cols()) {
    throw std::invalid_argument("affinity: similarity matrix is " + std::to_string(s.rows()) +
                                " x " + std::to_string(s.cols()) + ", not square");
  }
  if (!s.allFinite()) throw std::invalid_argument("affinity: similarity matrix has non-finite entries");
}

}  // namespace

Eigen::MatrixXd kernel_distance_squared(const Eigen::MatrixXd& similarity) {
  check_square(similarity);
  const Eigen::Index n = similarity.rows();
  Eigen::MatrixXd d2(n, n);
  for (Eigen::Index j = 0; j < n; ++j) {
    for (Eigen::Index i = 0; i < n; ++i) {
      d2(i, j) = std::max(0.0, similarity(i, i) + similarity(j, j) - 2.0 * similarity(i, j));
    }
    d2(j, j) = 0.0;
  }
  return d2;
}

Eigen::MatrixXd affinity_from_similarity(const Eigen::MatrixXd& similarity,
                                         const AffinityOptions& options) {
  check_square(similarity);
  const Eigen::Index n = similarity.rows();
  if (options.kind == AffinityKind::kRawKernel) {
    if ((similarity.array() < 0.0).any()) {
      throw std::invalid_argument("affinity: a raw kernel affinity needs similarities >= 0");
    }
    return 0.5 * (similarity + similarity.transpose());
  }
  if (options.scale_neighbor < 1) {
    throw std::invalid_argument("affinity: scale_neighbor must be >= 1, got " +
                                std::to_string(options.scale_neighbor));
  }
  const Eigen::MatrixXd d2 = kernel_distance_squared(similarity);
  Eigen::MatrixXd w = Eigen::MatrixXd::Zero(n, n);
  if (n < 2) return w;
  // sigma_i: distance to the n-th nearest other image.
  const Eigen::Index nth = std::min<Eigen::Index>(options.scale_neighbor, n - 1);
  Eigen::VectorXd sigma(n);
  std::vector<double> row(static_cast<std::size_t>(n - 1));
  for (Eigen::Index i = 0; i < n; ++i) {
    std::size_t t = 0;
    for (Eigen::Index j = 0; j < n; ++j) {
      if (j != i) row[t++] = d2(i, j);
    }
    std::nth_element(row.begin(), row.begin() + (nth - 1), row.end());
    sigma[i] = std::sqrt(row[static_cast<std::size_t>(nth - 1)]);
  }
  // An image with as many exact duplicates as the neighbour rank has sigma 0; a floor far below
  // every real distance keeps the weights defined (duplicates still get weight 1).
  const double largest = std::sqrt(d2.maxCoeff());
  if (largest == 0.0) {  // all images identical: one fully connected cluster
    w.setOnes();
    w.diagonal().setZero();
    return w;
  }
  sigma = sigma.cwiseMax(1e-9 * largest);
  for (Eigen::Index j = 0; j < n; ++j) {
    for (Eigen::Index i = 0; i < n; ++i) {
      if (i != j) w(i, j) = std::exp(-d2(i, j) / (sigma[i] * sigma[j]));
    }
  }
  return w;
}

}  // namespace tactus
