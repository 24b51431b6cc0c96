#include "algorithms/localization/kmeans.hpp"

#include <algorithm>
#include <stdexcept>

namespace tactus::localization {

int nearest_center(const Eigen::MatrixXd& centers, const Eigen::Ref<const Eigen::VectorXd>& x) {
  int best = 0;
  double best_d2 = (centers.col(0) - x).squaredNorm();
  for (int c = 1; c < centers.cols(); ++c) {
    const double d2 = (centers.col(c) - x).squaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      best = c;
    }
  }
  return best;
}

KMeansResult kmeans(const Eigen::MatrixXd& data, int k, Rng& rng, int max_iterations) {
  const Eigen::Index n = data.cols();
  if (n == 0 || k < 1) throw std::invalid_argument("kmeans: needs data and k >= 1");
  // k-means++: first centre uniform, then each next one with probability ~ squared distance to
  // the nearest centre so far. Stops early when every point coincides with a centre.
  std::vector<Eigen::Index> chosen{static_cast<Eigen::Index>(rng.below(static_cast<std::uint64_t>(n)))};
  Eigen::VectorXd d2 = (data.colwise() - data.col(chosen[0])).colwise().squaredNorm().transpose();
  while (static_cast<int>(chosen.size()) < k) {
    const double total = d2.sum();
    if (!(total > 0.0)) break;
    double u = rng.uniform() * total;
    Eigen::Index pick = n - 1;
    for (Eigen::Index j = 0; j < n; ++j) {
      u -= d2[j];
      if (u < 0.0) {
        pick = j;
        break;
      }
    }
    if (d2[pick] <= 0.0) {  // rounding at the end of the sum: take the farthest point instead
      d2.maxCoeff(&pick);
    }
    chosen.push_back(pick);
    d2 = d2.cwiseMin((data.colwise() - data.col(pick)).colwise().squaredNorm().transpose());
  }
  KMeansResult r;
  const int kk = static_cast<int>(chosen.size());
  r.centers.resize(data.rows(), kk);
  for (int c = 0; c < kk; ++c) r.centers.col(c) = data.col(chosen[static_cast<std::size_t>(c)]);
  r.labels.assign(static_cast<std::size_t>(n), -1);
  for (int it = 1; it <= max_iterations; ++it) {
    r.iterations = it;
    bool changed = false;
    for (Eigen::Index j = 0; j < n; ++j) {
      const int c = nearest_center(r.centers, data.col(j));
      if (c != r.labels[static_cast<std::size_t>(j)]) {
        r.labels[static_cast<std::size_t>(j)] = c;
        changed = true;
      }
    }
    Eigen::MatrixXd sums = Eigen::MatrixXd::Zero(data.rows(), kk);
    std::vector<int> counts(static_cast<std::size_t>(kk), 0);
    for (Eigen::Index j = 0; j < n; ++j) {
      const int c = r.labels[static_cast<std::size_t>(j)];
      sums.col(c) += data.col(j);
      ++counts[static_cast<std::size_t>(c)];
    }
    for (int c = 0; c < kk; ++c) {
      if (counts[static_cast<std::size_t>(c)] > 0) {
        r.centers.col(c) = sums.col(c) / counts[static_cast<std::size_t>(c)];
        continue;
      }
      // Empty cluster: take over the point farthest from its own centre.
      Eigen::Index far = 0;
      double far_d2 = -1.0;
      for (Eigen::Index j = 0; j < n; ++j) {
        const double dj = (data.col(j) - r.centers.col(r.labels[static_cast<std::size_t>(j)])).squaredNorm();
        if (dj > far_d2) {
          far_d2 = dj;
          far = j;
        }
      }
      r.centers.col(c) = data.col(far);
      r.labels[static_cast<std::size_t>(far)] = c;
      changed = true;
    }
    if (!changed) break;
  }
  return r;
}

}  // namespace tactus::localization
