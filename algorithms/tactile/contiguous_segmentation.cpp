#include "algorithms/tactile/contiguous_segmentation.hpp"

#include <limits>
#include <stdexcept>
#include <string>

namespace tactus {

namespace {

// Block sums of W over [a, b) x [a, b) and degree sums over [a, b), from prefix sums.
class SegmentCost {
 public:
  explicit SegmentCost(const Eigen::MatrixXd& w) : n_(w.rows()) {
    prefix_ = Eigen::MatrixXd::Zero(n_ + 1, n_ + 1);
    for (Eigen::Index j = 0; j < n_; ++j) {
      for (Eigen::Index i = 0; i < n_; ++i) {
        prefix_(i + 1, j + 1) = w(i, j) + prefix_(i, j + 1) + prefix_(i + 1, j) - prefix_(i, j);
      }
    }
    const Eigen::VectorXd degree = w.rowwise().sum();
    volume_ = Eigen::VectorXd::Zero(n_ + 1);
    for (Eigen::Index i = 0; i < n_; ++i) volume_[i + 1] = volume_[i] + degree[i];
  }

  // cut(A, rest) / vol(A) for A = frames a .. b-1; a segment without any weight costs 1 (it is
  // as disconnected from itself as from the rest).
  [[nodiscard]] double operator()(Eigen::Index a, Eigen::Index b) const {
    const double vol = volume_[b] - volume_[a];
    if (!(vol > 0.0)) return 1.0;
    const double assoc = prefix_(b, b) - prefix_(a, b) - prefix_(b, a) + prefix_(a, a);
    return 1.0 - assoc / vol;
  }

 private:
  Eigen::Index n_;
  Eigen::MatrixXd prefix_;
  Eigen::VectorXd volume_;
};

void check(const Eigen::MatrixXd& w) {
  if (w.rows() != w.cols()) {
    throw std::invalid_argument("contiguous segmentation: affinity is " + std::to_string(w.rows()) +
                                " x " + std::to_string(w.cols()) + ", not square");
  }
  if (!w.allFinite()) throw std::invalid_argument("contiguous segmentation: non-finite affinity");
}

}  // namespace

std::vector<int> contiguous_ncut_segments(const Eigen::MatrixXd& affinity, int k) {
  check(affinity);
  const auto n = static_cast<int>(affinity.rows());
  if (k < 1 || k > n) {
    throw std::invalid_argument("contiguous segmentation: k must be 1 .. " + std::to_string(n) +
                                " (the number of frames), got " + std::to_string(k));
  }
  const SegmentCost cost(affinity);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  // best(s, b): least cost of splitting frames 0 .. b-1 into s segments; from(s, b) the start of
  // the last of them.
  Eigen::MatrixXd best = Eigen::MatrixXd::Constant(k + 1, n + 1, kInf);
  Eigen::MatrixXi from = Eigen::MatrixXi::Zero(k + 1, n + 1);
  best(0, 0) = 0.0;
  for (int s = 1; s <= k; ++s) {
    // The remaining k - s segments need at least one frame each.
    for (int b = s; b <= n - (k - s); ++b) {
      for (int a = s - 1; a < b; ++a) {
        if (best(s - 1, a) == kInf) continue;
        const double c = best(s - 1, a) + cost(a, b);
        if (c < best(s, b)) {
          best(s, b) = c;
          from(s, b) = a;
        }
      }
    }
  }
  std::vector<int> bounds(static_cast<std::size_t>(k) + 1);
  bounds[static_cast<std::size_t>(k)] = n;
  for (int s = k; s >= 1; --s) {
    bounds[static_cast<std::size_t>(s) - 1] = from(s, bounds[static_cast<std::size_t>(s)]);
  }
  return bounds;
}

double contiguous_ncut_value(const Eigen::MatrixXd& affinity, const std::vector<int>& boundaries) {
  check(affinity);
  if (boundaries.size() < 2 || boundaries.front() != 0 || boundaries.back() != affinity.rows()) {
    throw std::invalid_argument("contiguous segmentation: boundaries must run from 0 to n");
  }
  const SegmentCost cost(affinity);
  double total = 0.0;
  for (std::size_t s = 0; s + 1 < boundaries.size(); ++s) {
    if (boundaries[s + 1] <= boundaries[s]) {
      throw std::invalid_argument("contiguous segmentation: boundaries must increase");
    }
    total += cost(boundaries[s], boundaries[s + 1]);
  }
  return total;
}

}  // namespace tactus
