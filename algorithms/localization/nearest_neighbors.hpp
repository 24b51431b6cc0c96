#pragma once
// Exact k-nearest-neighbour search by brute force over the columns of a matrix. The models here
// hold a few thousand points of at most 11 dimensions, where a linear scan beats tree building.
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
  explicit NearestNeighbors(Eigen::MatrixXd points) : points_(std::move(points)) {}

  [[nodiscard]] int size() const { return static_cast<int>(points_.cols()); }
  [[nodiscard]] int dimension() const { return static_cast<int>(points_.rows()); }
  [[nodiscard]] const Eigen::MatrixXd& points() const { return points_; }

  // The min(k, size()) nearest columns to `query`, nearest first; equal distances keep the lower
  // index first, so results never depend on the sort's internals. `out` is overwritten.
  void k_nearest(const Eigen::Ref<const Eigen::VectorXd>& query, int k, std::vector<Neighbor>& out) const;
  [[nodiscard]] Neighbor nearest(const Eigen::Ref<const Eigen::VectorXd>& query) const;

 private:
  Eigen::MatrixXd points_;  // dimension x count
  // Scratch of k_nearest: one object must not be queried from two threads at once.
  mutable Eigen::VectorXd d2_;
  mutable std::vector<int> order_;
};

}  // namespace tactus::localization
