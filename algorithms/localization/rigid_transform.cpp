#include "algorithms/localization/rigid_transform.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <stdexcept>

namespace tactus::localization {

Se2 rigid_transform_2d(const Eigen::Matrix2Xd& a, const Eigen::Matrix2Xd& b) {
  if (a.cols() != b.cols() || a.cols() < 1) {
    throw std::invalid_argument("rigid_transform_2d: needs two non-empty point sets of equal size");
  }
  const Eigen::Vector2d ca = a.rowwise().mean();
  const Eigen::Vector2d cb = b.rowwise().mean();
  // Cross-covariance B A^T of the centred sets.
  const Eigen::Matrix2d h = (b.colwise() - cb) * (a.colwise() - ca).transpose();
  Eigen::Matrix2d r = Eigen::Matrix2d::Identity();
  if (h.cwiseAbs().maxCoeff() > 0.0) {
    Eigen::JacobiSVD<Eigen::Matrix2d> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::Matrix2d d = Eigen::Matrix2d::Identity();
    if ((svd.matrixU() * svd.matrixV().transpose()).determinant() < 0.0) d(1, 1) = -1.0;
    r = svd.matrixU() * d * svd.matrixV().transpose();
  }
  const Eigen::Vector2d t = cb - r * ca;
  return {t.x(), t.y(), std::atan2(r(1, 0), r(0, 0))};
}

}  // namespace tactus::localization
