#include "algorithms/localization/nearest_neighbors.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace tactus::localization {

void NearestNeighbors::k_nearest(const Eigen::Ref<const Eigen::VectorXd>& query, int k,
                                 std::vector<Neighbor>& out) const {
  out.clear();
  const int n = size();
  k = std::min(k, n);
  if (k <= 0) return;
  d2_ = (points_.colwise() - query).colwise().squaredNorm().transpose();
  order_.resize(static_cast<std::size_t>(n));
  std::iota(order_.begin(), order_.end(), 0);
  const auto closer = [&](int a, int b) { return d2_[a] < d2_[b] || (d2_[a] == d2_[b] && a < b); };
  std::partial_sort(order_.begin(), order_.begin() + k, order_.end(), closer);
  for (int i = 0; i < k; ++i) out.push_back({order_[i], std::sqrt(d2_[order_[i]])});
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
