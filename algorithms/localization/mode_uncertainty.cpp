#include "algorithms/localization/mode_uncertainty.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <limits>

#include "algorithms/common/angles.hpp"

namespace tactus::localization {

void attach_particle_uncertainty(const Se2Kde& kde, std::vector<PoseMode>& modes, const std::vector<int>& site) {
  const std::size_t m = modes.size();
  if (m == 0) return;
  const bool votes = !site.empty();
  if (votes && site.size() != kde.size()) throw std::invalid_argument("mode uncertainty: one site per particle needed");
  // Distinct sites per mode (votes only).
  std::vector<std::vector<int>> sites(votes ? m : 0);
  const double total = kde.total_weight();
  const double cutoff2 = kde.cutoff() * kde.cutoff();
  // Per mode: weight, weighted sums of the tangent-space offsets d and of d d^T.
  std::vector<double> sw(m, 0.0);
  std::vector<Eigen::Vector3d> s1(m, Eigen::Vector3d::Zero());
  std::vector<Eigen::Matrix3d> s2(m, Eigen::Matrix3d::Zero());
  for (std::size_t j = 0; j < kde.size(); ++j) {
    const Se2 p = kde.particle(j);
    std::size_t best = m;
    double best_u2 = cutoff2;
    for (std::size_t k = 0; k < m; ++k) {
      const double u2 = kde.distance2(p, modes[k].pose);
      if (u2 <= best_u2) {
        best_u2 = u2;
        best = k;
      }
    }
    if (best == m) continue;
    const double w = kde.weight(j);
    const Se2& at = modes[best].pose;
    const Eigen::Vector3d d(p.x - at.x, p.y - at.y, angle_diff(p.theta, at.theta));
    sw[best] += w;
    s1[best] += w * d;
    s2[best] += w * d * d.transpose();
    if (votes) sites[best].push_back(site[j]);
  }
  const Se2Bandwidth& h = kde.bandwidth();
  const Eigen::Vector3d kernel(h.position_m * h.position_m, h.position_m * h.position_m, h.angle_rad * h.angle_rad);
  for (std::size_t k = 0; k < m; ++k) {
    modes[k].weight = total > 0.0 ? sw[k] / total : 0.0;
    Eigen::Matrix3d cov = votes ? Eigen::Matrix3d::Zero() : Eigen::Matrix3d(kernel.asDiagonal());
    if (sw[k] > 0.0) {
      const Eigen::Vector3d mean = s1[k] / sw[k];
      cov += s2[k] / sw[k] - mean * mean.transpose();
    }
    if (votes) {
      std::sort(sites[k].begin(), sites[k].end());
      const auto distinct = std::unique(sites[k].begin(), sites[k].end()) - sites[k].begin();
      cov /= static_cast<double>(std::max<std::ptrdiff_t>(1, distinct));
    }
    modes[k].covariance = 0.5 * (cov + cov.transpose());
  }
}

Eigen::Matrix3d right_composed_covariance(const Eigen::Matrix3d& cov, const Se2& pose, const Se2& offset) {
  // (p, theta) * (c, phi) = (p + R(theta) c, theta + phi): d/dtheta of R(theta) c = R(theta) [-c_y, c_x].
  const Eigen::Vector2d rc = pose.rotation() * offset.translation();
  Eigen::Matrix3d j = Eigen::Matrix3d::Identity();
  j(0, 2) = -rc.y();
  j(1, 2) = rc.x();
  return j * cov * j.transpose();
}

Eigen::Matrix3d inverse_covariance(const Eigen::Matrix3d& cov, const Se2& pose) {
  // inverse: (-R^T p, -theta). d/dp = -R^T; d/dtheta of -R(theta)^T p = -(dR/dtheta)^T p.
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  Eigen::Matrix3d j = Eigen::Matrix3d::Zero();
  j(0, 0) = -c;
  j(0, 1) = -s;
  j(1, 0) = s;
  j(1, 1) = -c;
  // dR^T/dtheta = [[-s, c], [-c, -s]]
  j(0, 2) = -(-s * pose.x + c * pose.y);
  j(1, 2) = -(-c * pose.x - s * pose.y);
  j(2, 2) = -1.0;
  return j * cov * j.transpose();
}

double position_mahalanobis2(const PoseMode& mode, const Eigen::Vector2d& e) {
  const Eigen::Matrix2d c = mode.covariance.topLeftCorner<2, 2>();
  const double det = c.determinant();
  if (!(det > 0.0)) return e.squaredNorm() == 0.0 ? 0.0 : std::numeric_limits<double>::infinity();
  return e.dot(c.inverse() * e);
}

}  // namespace tactus::localization
