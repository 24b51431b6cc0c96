#include "algorithms/localization/nearest_neighbors.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace tactus::localization {

NearestNeighbors::NearestNeighbors(Eigen::MatrixXd points) : points_(std::move(points)) {
  const int n = size();
  const int dim = dimension();
  // The sort key: the coordinate along the points' principal axis (the unit direction of their
  // largest spread), so that the key gap between two points is a tight lower bound of their
  // distance. Any unit direction keeps the search exact; this one makes it stop soonest.
  axis_ = Eigen::VectorXd::Zero(dim);
  if (n > 0 && dim > 0) {
    const Eigen::VectorXd mean = points_.rowwise().mean();
    const Eigen::MatrixXd centered = points_.colwise() - mean;
    const Eigen::MatrixXd cov = centered * centered.transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(cov);
    axis_ = eig.eigenvectors().col(dim - 1);
    if (!(axis_.allFinite()) || !(axis_.norm() > 0.0)) axis_ = Eigen::VectorXd::Unit(dim, 0);
    axis_.normalize();
  }
  std::vector<double> key(static_cast<std::size_t>(n)), norm(static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j) {
    key[static_cast<std::size_t>(j)] = axis_.dot(points_.col(j));
    norm[static_cast<std::size_t>(j)] = points_.col(j).norm();
  }
  index_by_key_.resize(static_cast<std::size_t>(n));
  std::iota(index_by_key_.begin(), index_by_key_.end(), 0);
  std::stable_sort(index_by_key_.begin(), index_by_key_.end(),
                   [&](int a, int b) { return key[static_cast<std::size_t>(a)] < key[static_cast<std::size_t>(b)]; });
  by_key_.resize(points_.rows(), n);
  keys_.resize(static_cast<std::size_t>(n));
  norms_.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const int j = index_by_key_[static_cast<std::size_t>(i)];
    by_key_.col(i) = points_.col(j);
    keys_[static_cast<std::size_t>(i)] = key[static_cast<std::size_t>(j)];
    norms_[static_cast<std::size_t>(i)] = norm[static_cast<std::size_t>(j)];
  }
}

namespace {

// (d2, index) before (e2, other): the order of a full sort by distance with ties by index.
inline bool before(double d2, int index, double e2, int other) { return d2 < e2 || (d2 == e2 && index < other); }

}  // namespace

void NearestNeighbors::k_nearest(const Eigen::Ref<const Eigen::VectorXd>& query, int k,
                                 std::vector<Neighbor>& out) const {
  out.clear();
  const int n = size();
  k = std::min(k, n);
  if (k <= 0) return;
  const int dim = dimension();
  const double* q = query.data();
  const double query_key = axis_.dot(query);
  const double query_norm = query.norm();
  // Visits points in order of their key gap to the query (the gap of their coordinates along
  // the principal axis), nearest gap first, keeping the k best sorted by (distance, index). Each
  // squared distance is summed in dimension order, 0 + e0^2 + e1^2 + ..., whichever order the
  // points are visited in, so the kept set and its order are those of a full sort. A gap g bounds
  // every farther point's distance from below (|a . (p - q)| <= |p - q| for a unit axis a); the
  // search stops when (g - slack)^2, less a relative margin, exceeds the k-th squared distance:
  // the slack and the margin cover the rounding of the keys and the sums, so no point that could
  // equal or beat the k-th is left out.
  kept_d2_.resize(static_cast<std::size_t>(k));
  order_.resize(static_cast<std::size_t>(k));
  int kept = 0;
  int hi = static_cast<int>(std::lower_bound(keys_.begin(), keys_.end(), query_key) - keys_.begin());
  int lo = hi - 1;
  while (lo >= 0 || hi < n) {
    const double gap_lo = lo >= 0 ? query_key - keys_[static_cast<std::size_t>(lo)] : std::numeric_limits<double>::infinity();
    const double gap_hi = hi < n ? keys_[static_cast<std::size_t>(hi)] - query_key : std::numeric_limits<double>::infinity();
    const bool take_lo = gap_lo <= gap_hi;
    const int i = take_lo ? lo-- : hi++;
    if (kept == k) {
      const double gap = take_lo ? gap_lo : gap_hi;
      const double slack = 1e-12 * (query_norm + norms_[static_cast<std::size_t>(i)]) + 1e-300;
      const double below = gap - slack;
      if (below > 0.0 && below * below * (1.0 - 1e-12) > kept_d2_[static_cast<std::size_t>(k - 1)]) break;
    }
    const double* p = by_key_.col(i).data();
    double d = 0.0;
    for (int r = 0; r < dim; ++r) {
      const double e = p[r] - q[r];
      d += e * e;
    }
    const int j = index_by_key_[static_cast<std::size_t>(i)];
    if (kept == k && !before(d, j, kept_d2_[static_cast<std::size_t>(k - 1)], order_[static_cast<std::size_t>(k - 1)])) continue;
    int at = kept < k ? kept++ : k - 1;
    while (at > 0 && before(d, j, kept_d2_[static_cast<std::size_t>(at - 1)], order_[static_cast<std::size_t>(at - 1)])) {
      kept_d2_[static_cast<std::size_t>(at)] = kept_d2_[static_cast<std::size_t>(at - 1)];
      order_[static_cast<std::size_t>(at)] = order_[static_cast<std::size_t>(at - 1)];
      --at;
    }
    kept_d2_[static_cast<std::size_t>(at)] = d;
    order_[static_cast<std::size_t>(at)] = j;
  }
  for (int i = 0; i < k; ++i) {
    out.push_back({order_[static_cast<std::size_t>(i)], std::sqrt(kept_d2_[static_cast<std::size_t>(i)])});
  }
}

Neighbor NearestNeighbors::nearest(const Eigen::Ref<const Eigen::VectorXd>& query) const {
  Neighbor best{-1, 0.0};
  double best2 = 0.0;
  for (int j = 0; j < size(); ++j) {
    const double d2 = (points_.col(j) - query).squaredNorm();
    if (best.index < 0 || d2 < best2) {
      best2 = d2;
      best.index = j;
    }
  }
  best.distance = std::sqrt(best2);
  return best;
}

}  // namespace tactus::localization
