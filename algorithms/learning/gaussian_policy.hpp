#pragma once
// The search distribution of episodic policy search (section 3.5): parameters theta ~ N(mean, cov)
// with a full covariance.
#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "algorithms/common/rng.hpp"

namespace tactus::learning {

class GaussianPolicy {
 public:
  // Throws InputError unless sizes agree, values are finite and cov is symmetric (to 1e-9
  // relative) and positive definite.
  GaussianPolicy(Eigen::VectorXd mean, Eigen::MatrixXd cov);
  // mean with an isotropic covariance sigma^2 I (sigma > 0).
  static GaussianPolicy isotropic(Eigen::VectorXd mean, double sigma);

  [[nodiscard]] Eigen::Index dims() const { return mean_.size(); }
  [[nodiscard]] const Eigen::VectorXd& mean() const { return mean_; }
  [[nodiscard]] const Eigen::MatrixXd& cov() const { return cov_; }

  // theta = mean + L xi with L L^T = cov (Cholesky) and xi standard normal from rng, drawn in
  // entry order: the same generator state gives the same samples on every platform.
  [[nodiscard]] Eigen::VectorXd sample(Rng& rng) const;
  // `count` samples, one per row (the layout reps_update takes).
  [[nodiscard]] Eigen::MatrixXd sample(Eigen::Index count, Rng& rng) const;

  // log N(theta; mean, cov).
  [[nodiscard]] double log_density(const Eigen::VectorXd& theta) const;

 private:
  Eigen::VectorXd mean_;
  Eigen::MatrixXd cov_;
  Eigen::LLT<Eigen::MatrixXd> llt_;
};

// KL(p || q) between two Gaussians of the same dimension (closed form).
[[nodiscard]] double kl_divergence(const GaussianPolicy& p, const GaussianPolicy& q);

// Makes a covariance symmetric positive definite in place: symmetrizes it, and when its smallest
// eigenvalue is below floor = max(floor_relative * largest eigenvalue, floor_absolute), raises
// every eigenvalue below the floor to it (eigen-decomposition, same eigenvectors). Returns how
// many eigenvalues were raised (0: the matrix is left exactly as symmetrized).
int floor_covariance(Eigen::MatrixXd& cov, double floor_relative, double floor_absolute);

}  // namespace tactus::learning
