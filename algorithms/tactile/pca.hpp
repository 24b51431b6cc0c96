#pragma once
// Principal component analysis of aligned tactile images (thesis section 3.3.1): the mean image,
// the principal directions from the SVD of the mean-free data, and the variance along each. The
// tactile feedback of a skill uses the scores of live frames on the first few components, so
// projection is allocation-free and cheap (one pass over the cells per component).
#include <Eigen/Core>

namespace tactus {

struct PcaModel {
  Eigen::VectorXd mean;                // d: mean image
  Eigen::MatrixXd components;          // d x k: unit principal directions, by decreasing variance
  Eigen::VectorXd explained_variance;  // k: variance of the data along each direction (1/(n-1))
  double total_variance = 0.0;         // sum of the variances of all d cells (trace of covariance)
  int sample_count = 0;                // n images the model was fitted to

  [[nodiscard]] int dims() const { return static_cast<int>(mean.size()); }
  [[nodiscard]] int count() const { return static_cast<int>(components.cols()); }
  // Fraction of the total variance along each kept direction (0 when the data do not vary).
  [[nodiscard]] Eigen::VectorXd explained_variance_ratio() const;

  // Scores of image x on the first scores.size() components: scores[c] = components.col(c) .
  // (x - mean). Allocates nothing; throws std::invalid_argument on size mismatch.
  void project(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> scores) const;
  [[nodiscard]] double score(const Eigen::Ref<const Eigen::VectorXd>& x, int component) const;
  // Scores of every column of `frames` (d x n) on the first k components: k x n.
  [[nodiscard]] Eigen::MatrixXd project_frames(const Eigen::MatrixXd& frames, int k) const;
  // mean + sum_c scores[c] components.col(c), for the first scores.size() components.
  [[nodiscard]] Eigen::VectorXd reconstruct(const Eigen::Ref<const Eigen::VectorXd>& scores) const;

  // Shapes agree and every number is finite; throws std::invalid_argument naming what is wrong.
  void validate() const;
};

// Fits `components` principal directions to the columns of `frames` (d x n, n >= 2,
// 1 <= components <= min(n, d)). Each direction's sign is fixed so that its entry of largest
// magnitude is positive, so the same data give the same model. Throws std::invalid_argument.
PcaModel fit_pca(const Eigen::MatrixXd& frames, int components);

}  // namespace tactus
