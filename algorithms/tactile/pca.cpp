#include "algorithms/tactile/pca.hpp"

#include <Eigen/SVD>
#include <stdexcept>
#include <string>

namespace tactus {

Eigen::VectorXd PcaModel::explained_variance_ratio() const {
  if (!(total_variance > 0.0)) return Eigen::VectorXd::Zero(explained_variance.size());
  return explained_variance / total_variance;
}

void PcaModel::project(const Eigen::Ref<const Eigen::VectorXd>& x,
                       Eigen::Ref<Eigen::VectorXd> scores) const {
  if (x.size() != mean.size() || scores.size() > components.cols()) {
    throw std::invalid_argument("pca: projecting " + std::to_string(x.size()) + " values on " +
                                std::to_string(scores.size()) + " components of a model of " +
                                std::to_string(mean.size()) + " dims and " +
                                std::to_string(components.cols()) + " components");
  }
  // Fused expression: no temporary for x - mean.
  for (Eigen::Index c = 0; c < scores.size(); ++c) {
    scores[c] = (components.col(c).array() * (x.array() - mean.array())).sum();
  }
}

double PcaModel::score(const Eigen::Ref<const Eigen::VectorXd>& x, int component) const {
  if (x.size() != mean.size() || component < 0 || component >= components.cols()) {
    throw std::invalid_argument("pca: score of component " + std::to_string(component) + " of " +
                                std::to_string(components.cols()) + " for " +
                                std::to_string(x.size()) + " values (model of " +
                                std::to_string(mean.size()) + " dims)");
  }
  return (components.col(component).array() * (x.array() - mean.array())).sum();
}

Eigen::MatrixXd PcaModel::project_frames(const Eigen::MatrixXd& frames, int k) const {
  if (frames.rows() != mean.size() || k < 0 || k > components.cols()) {
    throw std::invalid_argument("pca: projecting frames of " + std::to_string(frames.rows()) +
                                " values on " + std::to_string(k) + " components (model of " +
                                std::to_string(mean.size()) + " dims, " +
                                std::to_string(components.cols()) + " components)");
  }
  return components.leftCols(k).transpose() * (frames.colwise() - mean);
}

Eigen::VectorXd PcaModel::reconstruct(const Eigen::Ref<const Eigen::VectorXd>& scores) const {
  if (scores.size() > components.cols()) {
    throw std::invalid_argument("pca: " + std::to_string(scores.size()) +
                                " scores for a model of " + std::to_string(components.cols()) +
                                " components");
  }
  return mean + components.leftCols(scores.size()) * scores;
}

void PcaModel::validate() const {
  const auto fail = [](const std::string& what) { throw std::invalid_argument("pca model: " + what); };
  if (mean.size() == 0) fail("empty mean");
  if (components.rows() != mean.size()) {
    fail("components have " + std::to_string(components.rows()) + " rows for a mean of " +
         std::to_string(mean.size()));
  }
  if (explained_variance.size() != components.cols()) {
    fail(std::to_string(explained_variance.size()) + " explained variances for " +
         std::to_string(components.cols()) + " components");
  }
  if (!mean.allFinite() || !components.allFinite() || !explained_variance.allFinite() ||
      !std::isfinite(total_variance)) {
    fail("non-finite numbers");
  }
  if (sample_count < 0) fail("negative sample count");
}

PcaModel fit_pca(const Eigen::MatrixXd& frames, int components) {
  const Eigen::Index d = frames.rows(), n = frames.cols();
  if (n < 2) throw std::invalid_argument("pca: needs at least 2 images, got " + std::to_string(n));
  if (components < 1 || components > std::min(n, d)) {
    throw std::invalid_argument("pca: components must be 1 .. " + std::to_string(std::min(n, d)) +
                                " (min of images and cells), got " + std::to_string(components));
  }
  if (!frames.allFinite()) throw std::invalid_argument("pca: non-finite values in the images");
  PcaModel model;
  model.sample_count = static_cast<int>(n);
  model.mean = frames.rowwise().mean();
  // Rows are images: X = U S V^T, the principal directions are the columns of V and the variance
  // along direction c is S_c^2 / (n - 1).
  const Eigen::MatrixXd centred = (frames.colwise() - model.mean).transpose();
  Eigen::BDCSVD<Eigen::MatrixXd> svd(centred, Eigen::ComputeThinV);
  const Eigen::VectorXd& sigma = svd.singularValues();
  model.components = svd.matrixV().leftCols(components);
  model.explained_variance = sigma.head(components).array().square() / static_cast<double>(n - 1);
  model.total_variance = sigma.squaredNorm() / static_cast<double>(n - 1);
  for (int c = 0; c < components; ++c) {
    Eigen::Index largest = 0;
    model.components.col(c).cwiseAbs().maxCoeff(&largest);
    if (model.components(largest, c) < 0.0) model.components.col(c) *= -1.0;
  }
  return model;
}

}  // namespace tactus
