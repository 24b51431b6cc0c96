#include "algorithms/tactile/kernel_segmentation.hpp"

#include <limits>
#include <stdexcept>
#include <string>

namespace tactus {

namespace {

// prefix(i, j) = sum of K over rows < i and columns < j.
Eigen::MatrixXd prefix_sums(const Eigen::MatrixXd& k) {
  const auto n = k.rows();
  Eigen::MatrixXd p = Eigen::MatrixXd::Zero(n + 1, n + 1);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < n; ++j) p(i + 1, j + 1) = k(i, j) + p(i, j + 1) + p(i + 1, j) - p(i, j);
  }
  return p;
}

double block_sum(const Eigen::MatrixXd& p, int a, int b) { return p(b, b) - p(a, b) - p(b, a) + p(a, a); }

}  // namespace

double segment_scatter(const Eigen::MatrixXd& kernel, int first, int end) {
  double diag = 0;
  for (int i = first; i < end; ++i) diag += kernel(i, i);
  return diag - kernel.block(first, first, end - first, end - first).sum() / (end - first);
}

std::vector<int> kernel_k_segments(const Eigen::MatrixXd& kernel, int k, int min_length) {
  const int n = static_cast<int>(kernel.rows());
  if (kernel.cols() != n || !kernel.allFinite()) throw std::invalid_argument("kernel segmentation: the kernel must be square and finite");
  if (k < 1 || min_length < 1 || static_cast<long long>(k) * min_length > n) {
    throw std::invalid_argument("kernel segmentation: " + std::to_string(k) + " segments of at least " +
                                std::to_string(min_length) + " frames do not fit in " + std::to_string(n) + " frames");
  }
  const Eigen::MatrixXd p = prefix_sums(kernel);
  Eigen::VectorXd diag_prefix(n + 1);
  diag_prefix[0] = 0;
  for (int i = 0; i < n; ++i) diag_prefix[i + 1] = diag_prefix[i] + kernel(i, i);
  const auto scatter = [&](int a, int b) { return diag_prefix[b] - diag_prefix[a] - block_sum(p, a, b) / (b - a); };

  constexpr double kInf = std::numeric_limits<double>::infinity();
  // cost(s, j): best scatter of frames [0, j) in s segments; from(s, j): start of the last one.
  Eigen::MatrixXd cost = Eigen::MatrixXd::Constant(k + 1, n + 1, kInf);
  Eigen::MatrixXi from = Eigen::MatrixXi::Zero(k + 1, n + 1);
  cost(0, 0) = 0;
  for (int s = 1; s <= k; ++s) {
    for (int j = s * min_length; j <= n - (k - s) * min_length; ++j) {
      for (int i = (s - 1) * min_length; i <= j - min_length; ++i) {
        if (cost(s - 1, i) == kInf) continue;
        const double c = cost(s - 1, i) + scatter(i, j);
        if (c < cost(s, j)) {  // strict: the earliest boundary wins ties, the same every time
          cost(s, j) = c;
          from(s, j) = i;
        }
      }
    }
  }
  std::vector<int> b(static_cast<std::size_t>(k + 1));
  b[static_cast<std::size_t>(k)] = n;
  for (int s = k; s >= 1; --s) b[static_cast<std::size_t>(s - 1)] = from(s, b[static_cast<std::size_t>(s)]);
  return b;
}

}  // namespace tactus
