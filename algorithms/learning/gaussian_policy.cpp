#include "algorithms/learning/gaussian_policy.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <numbers>
#include <string>

#include "algorithms/common/error.hpp"

namespace tactus::learning {

GaussianPolicy::GaussianPolicy(Eigen::VectorXd mean, Eigen::MatrixXd cov)
    : mean_(std::move(mean)), cov_(std::move(cov)) {
  const Eigen::Index n = mean_.size();
  if (n < 1) throw InputError("Gaussian policy: the mean is empty");
  if (cov_.rows() != n || cov_.cols() != n) {
    throw InputError("Gaussian policy: covariance is " + std::to_string(cov_.rows()) + " x " +
                     std::to_string(cov_.cols()) + " for a mean of " + std::to_string(n) + " entries");
  }
  if (!mean_.allFinite()) throw InputError("Gaussian policy: the mean has a non-finite entry");
  if (!cov_.allFinite()) throw InputError("Gaussian policy: the covariance has a non-finite entry");
  const double scale = cov_.cwiseAbs().maxCoeff();
  if ((cov_ - cov_.transpose()).cwiseAbs().maxCoeff() > 1e-9 * scale) {
    throw InputError("Gaussian policy: the covariance is not symmetric");
  }
  llt_.compute(cov_);
  if (llt_.info() != Eigen::Success || !(llt_.matrixL().toDenseMatrix().diagonal().minCoeff() > 0.0)) {
    throw InputError("Gaussian policy: the covariance is not positive definite");
  }
}

GaussianPolicy GaussianPolicy::isotropic(Eigen::VectorXd mean, double sigma) {
  if (!(sigma > 0.0) || !std::isfinite(sigma)) {
    throw InputError("Gaussian policy: sigma must be a positive number");
  }
  const Eigen::Index n = mean.size();
  return GaussianPolicy(std::move(mean), Eigen::MatrixXd::Identity(n, n) * (sigma * sigma));
}

Eigen::VectorXd GaussianPolicy::sample(Rng& rng) const {
  Eigen::VectorXd xi(dims());
  for (Eigen::Index i = 0; i < dims(); ++i) xi[i] = rng.normal();
  return mean_ + llt_.matrixL() * xi;
}

Eigen::MatrixXd GaussianPolicy::sample(Eigen::Index count, Rng& rng) const {
  if (count < 0) throw InputError("Gaussian policy: negative sample count");
  Eigen::MatrixXd out(count, dims());
  for (Eigen::Index k = 0; k < count; ++k) out.row(k) = sample(rng).transpose();
  return out;
}

double GaussianPolicy::log_density(const Eigen::VectorXd& theta) const {
  const Eigen::VectorXd u = llt_.matrixL().solve(theta - mean_);
  const double log_det = 2.0 * llt_.matrixL().toDenseMatrix().diagonal().array().log().sum();
  return -0.5 * (u.squaredNorm() + log_det + static_cast<double>(dims()) * std::log(2.0 * std::numbers::pi));
}

double kl_divergence(const GaussianPolicy& p, const GaussianPolicy& q) {
  if (p.dims() != q.dims()) throw InputError("KL divergence: the policies have different dimensions");
  const Eigen::LLT<Eigen::MatrixXd> lq(q.cov());
  const Eigen::LLT<Eigen::MatrixXd> lp(p.cov());
  const Eigen::MatrixXd lq_dense = lq.matrixL();
  const Eigen::MatrixXd lp_dense = lp.matrixL();
  const double log_det_q = 2.0 * lq_dense.diagonal().array().log().sum();
  const double log_det_p = 2.0 * lp_dense.diagonal().array().log().sum();
  const double trace = lq.solve(p.cov()).trace();
  const Eigen::VectorXd u = lq.matrixL().solve(q.mean() - p.mean());
  return 0.5 * (trace + u.squaredNorm() - static_cast<double>(p.dims()) + log_det_q - log_det_p);
}

int floor_covariance(Eigen::MatrixXd& cov, double floor_relative, double floor_absolute) {
  cov = (0.5 * (cov + cov.transpose())).eval();
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(cov);
  Eigen::VectorXd values = eig.eigenvalues();
  const double floor = std::max(floor_relative * values.maxCoeff(), floor_absolute);
  int raised = 0;
  for (Eigen::Index i = 0; i < values.size(); ++i) {
    if (!(values[i] >= floor)) {
      values[i] = floor;
      ++raised;
    }
  }
  if (raised > 0) {
    cov = eig.eigenvectors() * values.asDiagonal() * eig.eigenvectors().transpose();
    cov = (0.5 * (cov + cov.transpose())).eval();
  }
  return raised;
}

}  // namespace tactus::learning
