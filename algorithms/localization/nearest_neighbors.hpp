#pragma once
// Exact k-nearest-neighbour search over the columns of a matrix. The models here hold a few
// thousand points of at most 11 dimensions: a scan of the points sorted by their coordinate along
// the principal axis, outward from the query's, which stops where no farther point can be nearer
// (cheaper than a tree, exact).
#include <Eigen/Core>
#include <vector>

namespace tactus::localization {

struct Neighbor {
  int index = 0;
  double distance = 0.0;  // Euclidean
};

class NearestNeighbors {
 public:
  NearestNeighbors() = default;
  explicit NearestNeighbors(Eigen::MatrixXd points);

  [[nodiscard]] int size() const { return static_cast<int>(points_.cols()); }
  [[nodiscard]] int dimension() const { return static_cast<int>(points_.rows()); }
  [[nodiscard]] const Eigen::MatrixXd& points() const { return points_; }

  // The min(k, size()) nearest columns to `query`, nearest first; equal distances keep the lower
  // index first, so results never depend on the sort's internals. `out` is overwritten.
  void k_nearest(const Eigen::Ref<const Eigen::VectorXd>& query, int k, std::vector<Neighbor>& out) const;
  [[nodiscard]] Neighbor nearest(const Eigen::Ref<const Eigen::VectorXd>& query) const;

 private:
  Eigen::MatrixXd points_;  // dimension x count
  // The points in order of their coordinate along a unit axis (the principal one), for
  // k_nearest: |a . (p - q)| <= |p - q|, so a search outward from the query's coordinate can
  // stop once the coordinate gap exceeds the k-th best distance so far.
  Eigen::VectorXd axis_;
  Eigen::MatrixXd by_key_;          // dimension x count, columns in key order
  std::vector<double> keys_;        // ascending
  std::vector<double> norms_;       // Euclidean norm of each by_key_ column (rounding slack)
  std::vector<int> index_by_key_;   // column of points_ of each by_key_ column
  // Scratch of k_nearest: one object must not be queried from two threads at once.
  mutable std::vector<double> kept_d2_;
  mutable std::vector<int> order_;
};

}  // namespace tactus::localization
