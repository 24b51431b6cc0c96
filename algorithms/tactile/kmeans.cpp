#include "algorithms/tactile/kmeans.hpp"

#include <limits>
#include <map>
#include <stdexcept>
#include <string>

namespace tactus {

std::vector<int> canonical_labels(const std::vector<int>& labels) {
  std::map<int, int> renumber;
  std::vector<int> out(labels.size());
  for (std::size_t i = 0; i < labels.size(); ++i) {
    auto [it, inserted] = renumber.try_emplace(labels[i], static_cast<int>(renumber.size()));
    out[i] = it->second;
  }
  return out;
}

namespace {

// k-means++: the first centre uniformly, each next one with probability proportional to the
// squared distance to the nearest centre chosen so far.
Eigen::MatrixXd seed_centers(const Eigen::MatrixXd& points, int k, Rng& rng) {
  const Eigen::Index n = points.rows();
  Eigen::MatrixXd centers(k, points.cols());
  centers.row(0) = points.row(static_cast<Eigen::Index>(rng.below(static_cast<std::uint64_t>(n))));
  Eigen::VectorXd nearest = (points.rowwise() - centers.row(0)).rowwise().squaredNorm();
  for (int c = 1; c < k; ++c) {
    const double total = nearest.sum();
    Eigen::Index chosen = -1;
    if (total > 0.0) {
      const double target = rng.uniform() * total;
      double running = 0.0;
      for (Eigen::Index i = 0; i < n; ++i) {
        if (nearest[i] <= 0.0) continue;
        chosen = i;  // the last candidate also catches a target rounded past the running sum
        running += nearest[i];
        if (running > target) break;
      }
    } else {
      // All points coincide with chosen centres: any point will do.
      chosen = static_cast<Eigen::Index>(rng.below(static_cast<std::uint64_t>(n)));
    }
    centers.row(c) = points.row(chosen);
    nearest = nearest.cwiseMin((points.rowwise() - centers.row(c)).rowwise().squaredNorm());
  }
  return centers;
}

// Index of the nearest centre (the lowest index on ties) and the squared distance to it.
int nearest_center(const Eigen::MatrixXd& centers, const Eigen::MatrixXd& points, Eigen::Index i,
                   double& dist2) {
  int best = 0;
  dist2 = std::numeric_limits<double>::infinity();
  for (Eigen::Index c = 0; c < centers.rows(); ++c) {
    const double d = (points.row(i) - centers.row(c)).squaredNorm();
    if (d < dist2) {
      dist2 = d;
      best = static_cast<int>(c);
    }
  }
  return best;
}

KMeansResult lloyd(const Eigen::MatrixXd& points, Eigen::MatrixXd centers, int max_iterations) {
  const Eigen::Index n = points.rows();
  const int k = static_cast<int>(centers.rows());
  std::vector<int> labels(static_cast<std::size_t>(n), -1);
  Eigen::VectorXd dist2(n);
  for (int iter = 0; iter < max_iterations; ++iter) {
    bool changed = false;
    for (Eigen::Index i = 0; i < n; ++i) {
      const int l = nearest_center(centers, points, i, dist2[i]);
      if (l != labels[static_cast<std::size_t>(i)]) {
        labels[static_cast<std::size_t>(i)] = l;
        changed = true;
      }
    }
    if (!changed) break;
    Eigen::MatrixXd sums = Eigen::MatrixXd::Zero(k, points.cols());
    std::vector<int> counts(static_cast<std::size_t>(k), 0);
    for (Eigen::Index i = 0; i < n; ++i) {
      sums.row(labels[static_cast<std::size_t>(i)]) += points.row(i);
      ++counts[static_cast<std::size_t>(labels[static_cast<std::size_t>(i)])];
    }
    for (int c = 0; c < k; ++c) {
      if (counts[static_cast<std::size_t>(c)] > 0) {
        centers.row(c) = sums.row(c) / counts[static_cast<std::size_t>(c)];
      } else {
        // An empty cluster takes over the point farthest from its centre.
        Eigen::Index far = 0;
        dist2.maxCoeff(&far);
        centers.row(c) = points.row(far);
        dist2[far] = 0.0;
      }
    }
  }
  KMeansResult result;
  result.inertia = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    labels[static_cast<std::size_t>(i)] = nearest_center(centers, points, i, dist2[i]);
    result.inertia += dist2[i];
  }
  result.labels = std::move(labels);
  result.centers = std::move(centers);
  return result;
}

}  // namespace

KMeansResult kmeans(const Eigen::MatrixXd& points, int k, Rng& rng, const KMeansOptions& options) {
  const Eigen::Index n = points.rows();
  if (k < 1 || k > n) {
    throw std::invalid_argument("k-means: k must be 1 .. " + std::to_string(n) +
                                " (the number of points), got " + std::to_string(k));
  }
  if (!points.allFinite()) throw std::invalid_argument("k-means: non-finite points");
  if (options.restarts < 1 || options.max_iterations < 1) {
    throw std::invalid_argument("k-means: restarts and max_iterations must be >= 1");
  }
  KMeansResult best;
  best.inertia = std::numeric_limits<double>::infinity();
  for (int r = 0; r < options.restarts; ++r) {
    KMeansResult result = lloyd(points, seed_centers(points, k, rng), options.max_iterations);
    if (result.inertia < best.inertia) best = std::move(result);
  }
  // Renumber by first appearance, centres along.
  const std::vector<int> canonical = canonical_labels(best.labels);
  Eigen::MatrixXd centers(k, points.cols());
  std::vector<bool> placed(static_cast<std::size_t>(k), false);
  int next_unused = 0;
  for (std::size_t i = 0; i < canonical.size(); ++i) {
    const auto c = static_cast<std::size_t>(canonical[i]);
    if (!placed[c]) {
      centers.row(canonical[i]) = best.centers.row(best.labels[i]);
      placed[c] = true;
      next_unused = std::max(next_unused, canonical[i] + 1);
    }
  }
  // Centres that ended up without points (possible with duplicate points) keep the last labels.
  int extra = next_unused;
  std::vector<bool> used_old(static_cast<std::size_t>(k), false);
  for (int l : best.labels) used_old[static_cast<std::size_t>(l)] = true;
  for (int c = 0; c < k; ++c) {
    if (!used_old[static_cast<std::size_t>(c)]) centers.row(extra++) = best.centers.row(c);
  }
  best.centers = std::move(centers);
  best.labels = canonical;
  return best;
}

}  // namespace tactus
