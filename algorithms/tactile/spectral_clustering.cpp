#include "algorithms/tactile/spectral_clustering.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <stdexcept>
#include <string>

namespace tactus {

SpectralEmbedding shi_malik_embedding(const Eigen::MatrixXd& affinity, int k) {
  const Eigen::Index n = affinity.rows();
  if (affinity.cols() != n) {
    throw std::invalid_argument("spectral clustering: affinity is " + std::to_string(n) + " x " +
                                std::to_string(affinity.cols()) + ", not square");
  }
  if (k < 1 || k > n) {
    throw std::invalid_argument("spectral clustering: k must be 1 .. " + std::to_string(n) +
                                " (the number of images), got " + std::to_string(k));
  }
  if (!affinity.allFinite() || (affinity.array() < 0.0).any()) {
    throw std::invalid_argument("spectral clustering: affinity must be finite and >= 0");
  }
  const double scale = affinity.cwiseAbs().maxCoeff();
  if (((affinity - affinity.transpose()).cwiseAbs().array() > 1e-12 * scale).any()) {
    throw std::invalid_argument("spectral clustering: affinity is not symmetric");
  }
  const Eigen::VectorXd degree = affinity.rowwise().sum();
  // D^-1/2, with 0 for images of zero degree (see the header).
  Eigen::VectorXd inv_sqrt(n);
  for (Eigen::Index i = 0; i < n; ++i) inv_sqrt[i] = degree[i] > 0.0 ? 1.0 / std::sqrt(degree[i]) : 0.0;
  // M = D^-1/2 W D^-1/2 = I - L_sym: the smallest lambda of L_sym are the largest eigenvalues of M.
  Eigen::MatrixXd m = inv_sqrt.asDiagonal() * affinity * inv_sqrt.asDiagonal();
  m = 0.5 * (m + m.transpose());
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(m);
  if (solver.info() != Eigen::Success) {
    throw std::runtime_error("spectral clustering: eigen decomposition did not converge");
  }
  SpectralEmbedding out;
  out.u.resize(n, k);
  out.eigenvalues.resize(k);
  for (int c = 0; c < k; ++c) {
    const Eigen::Index src = n - 1 - c;  // eigenvalues of M ascend
    out.eigenvalues[c] = 1.0 - solver.eigenvalues()[src];
    Eigen::VectorXd v = solver.eigenvectors().col(src);
    Eigen::Index largest = 0;
    v.cwiseAbs().maxCoeff(&largest);
    if (v[largest] < 0.0) v = -v;
    out.u.col(c) = inv_sqrt.asDiagonal() * v;
  }
  return out;
}

SpectralClustering shi_malik_clustering(const Eigen::MatrixXd& affinity, int k, Rng& rng,
                                        const KMeansOptions& kmeans_options) {
  SpectralClustering out;
  out.embedding = shi_malik_embedding(affinity, k);
  KMeansResult km = kmeans(out.embedding.u, k, rng, kmeans_options);
  out.labels = std::move(km.labels);
  out.inertia = km.inertia;
  return out;
}

}  // namespace tactus
