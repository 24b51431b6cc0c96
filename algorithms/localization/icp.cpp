#include "algorithms/localization/icp.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "algorithms/common/angles.hpp"
#include "algorithms/localization/rigid_transform.hpp"

namespace tactus::localization {

namespace {

constexpr double kCmPerM = 100.0;

void check_params(const IcpParams& p) {
  if (!(p.appearance_weight_cm_per_kpa >= 0.0)) throw std::invalid_argument("icp: weight must be >= 0");
  if (p.max_iterations < 1) throw std::invalid_argument("icp: max_iterations must be >= 1");
  if (p.starts < 1) throw std::invalid_argument("icp: starts must be >= 1");
}

Eigen::VectorXd joint_vector(const Eigen::Vector2d& p_m, const Appearance& a, double w) {
  Eigen::VectorXd v(2 + kPatchCells);
  v.head<2>() = kCmPerM * p_m;
  v.tail<kPatchCells>() = w * a;
  return v;
}

}  // namespace

IcpModel make_icp_model(const IcpParams& params, Eigen::Matrix2Xd points_m,
                        Eigen::MatrixXd appearances_kpa, ReachableAngles reachable) {
  check_params(params);
  if (appearances_kpa.rows() != kPatchCells || appearances_kpa.cols() != points_m.cols()) {
    throw std::invalid_argument("icp model: " + std::to_string(points_m.cols()) + " points but " +
                                std::to_string(appearances_kpa.cols()) + " appearances of " +
                                std::to_string(appearances_kpa.rows()) + " values (expected " +
                                std::to_string(kPatchCells) + ")");
  }
  IcpModel m;
  m.params = params;
  const Eigen::Index n = points_m.cols();
  Eigen::MatrixXd joint(2 + kPatchCells, n);
  for (Eigen::Index j = 0; j < n; ++j) {
    joint.col(j) = joint_vector(points_m.col(j), appearances_kpa.col(j),
                                params.appearance_weight_cm_per_kpa);
  }
  if (n > 0) m.centroid_m = points_m.rowwise().mean();
  m.points_m = std::move(points_m);
  m.appearances_kpa = std::move(appearances_kpa);
  m.joint = NearestNeighbors(std::move(joint));
  m.reachable = std::move(reachable);
  return m;
}

IcpModel fit_icp(const std::vector<TrainingGrasp>& grasps, const IcpParams& params) {
  std::size_t n = 0;
  for (const auto& g : grasps) n += g.observations.size();
  Eigen::Matrix2Xd pts(2, static_cast<Eigen::Index>(n));
  Eigen::MatrixXd app(kPatchCells, static_cast<Eigen::Index>(n));
  Eigen::Index j = 0;
  for (const auto& g : grasps) {
    const Se2 to_object = g.object_pose.inverse();
    for (const auto& o : g.observations) {
      pts.col(j) = to_object.apply(o.position_m);
      app.col(j) = o.appearance_kpa;
      ++j;
    }
  }
  return make_icp_model(params, std::move(pts), std::move(app), ReachableAngles::from_training(grasps, params.prior));
}

IcpAlignment icp_align(const IcpModel& model, const std::vector<Observation>& observations,
                       const Se2& start) {
  const IcpParams& p = model.params;
  const Eigen::Index n = static_cast<Eigen::Index>(observations.size());
  IcpAlignment out;
  out.hand_to_object = start;
  if (n == 0 || model.size() == 0) return out;
  Eigen::Matrix2Xd a(2, n), b(2, n);
  Eigen::VectorXd query(2 + kPatchCells);
  double previous = 0.0;
  for (int it = 0;; ++it) {
    double sum = 0.0;
    for (Eigen::Index i = 0; i < n; ++i) {
      const Observation& o = observations[static_cast<std::size_t>(i)];
      a.col(i) = out.hand_to_object.apply(o.position_m);
      query.head<2>() = kCmPerM * a.col(i);
      query.tail<kPatchCells>() = p.appearance_weight_cm_per_kpa * o.appearance_kpa;
      const Neighbor nb = model.joint.nearest(query);
      b.col(i) = model.points_m.col(nb.index);
      sum += nb.distance;
    }
    const double mean = sum / static_cast<double>(n);
    out.mean_distance_cm = mean;
    if (it == p.max_iterations || mean <= p.threshold_cm || (it > 0 && previous - mean < p.tolerance_cm)) break;
    previous = mean;
    // Accumulate: R_total = R R_total, t_total = R t_total + t.
    out.hand_to_object = rigid_transform_2d(a, b) * out.hand_to_object;
    out.iterations = it + 1;
  }
  return out;
}

Eigen::Matrix3d icp_pose_covariance(const IcpModel& model, const std::vector<Observation>& observations,
                                    const Se2& hand_to_object) {
  const IcpParams& p = model.params;
  const Eigen::Index n = static_cast<Eigen::Index>(observations.size());
  if (n == 0 || model.size() == 0) return Eigen::Matrix3d::Zero();
  const Se2 pose = hand_to_object.inverse();  // object frame -> hand plane
  const Eigen::Matrix2d r = pose.rotation();
  Eigen::Matrix2d dr;  // dR/dtheta
  dr << -r(1, 0), -r(0, 0), r(0, 0), -r(1, 0);
  Eigen::VectorXd query(2 + kPatchCells);
  std::vector<Eigen::Vector2d> matched(static_cast<std::size_t>(n));
  std::vector<Eigen::Matrix2d> shape(static_cast<std::size_t>(n));
  double residual2 = 0.0;
  const double r2 = p.neighborhood_m * p.neighborhood_m;
  for (Eigen::Index i = 0; i < n; ++i) {
    const Observation& o = observations[static_cast<std::size_t>(i)];
    const Eigen::Vector2d a = hand_to_object.apply(o.position_m);
    query.head<2>() = kCmPerM * a;
    query.tail<kPatchCells>() = p.appearance_weight_cm_per_kpa * o.appearance_kpa;
    const Eigen::Vector2d b = model.points_m.col(model.joint.nearest(query).index);
    matched[static_cast<std::size_t>(i)] = b;
    residual2 += (a - b).squaredNorm();
    // Local shape of the model cloud about the match.
    Eigen::Vector2d s1 = Eigen::Vector2d::Zero();
    Eigen::Matrix2d s2 = Eigen::Matrix2d::Zero();
    int count = 0;
    for (Eigen::Index j = 0; j < model.points_m.cols(); ++j) {
      const Eigen::Vector2d d = model.points_m.col(j) - b;
      if (d.squaredNorm() > r2) continue;
      s1 += d;
      s2 += d * d.transpose();
      ++count;
    }
    Eigen::Matrix2d c = Eigen::Matrix2d::Zero();
    if (count > 1) c = s2 / count - (s1 / count) * (s1 / count).transpose();
    shape[static_cast<std::size_t>(i)] = r * c * r.transpose();
  }
  // Residual variance per axis, with a floor of a tenth of the neighbourhood so a perfect fit
  // is not taken as certainty.
  const double sigma2 = std::max(residual2 / (2.0 * static_cast<double>(n)), 0.01 * r2);
  Eigen::Matrix3d info = Eigen::Matrix3d::Zero();
  for (Eigen::Index i = 0; i < n; ++i) {
    Eigen::Matrix<double, 2, 3> jac;
    jac.leftCols<2>().setIdentity();
    jac.col(2) = dr * matched[static_cast<std::size_t>(i)];
    const Eigen::Matrix2d omega = (shape[static_cast<std::size_t>(i)] + sigma2 * Eigen::Matrix2d::Identity()).inverse();
    info += jac.transpose() * omega * jac;
  }
  info /= static_cast<double>(n);
  const Eigen::FullPivLU<Eigen::Matrix3d> lu(info);
  if (!lu.isInvertible()) return Eigen::Matrix3d::Zero();
  const Eigen::Matrix3d cov = lu.inverse();
  return 0.5 * (cov + cov.transpose());
}

std::vector<Se2> icp_starts(const IcpModel& model, const std::vector<Observation>& observations) {
  const IcpParams& p = model.params;
  if (p.init == IcpInit::kIdentity || observations.empty()) return {Se2::identity()};
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  for (const auto& o : observations) c += o.position_m;
  c /= static_cast<double>(observations.size());
  const int count = p.init == IcpInit::kCentroid ? 1 : p.starts;
  // Turns of T, which maps the hand plane into the object frame (its angle is minus the
  // object's): equally spaced round the circle, or spread over the reachable object angles.
  std::vector<double> turns;
  if (count > 1 && model.reachable.restricts()) {
    for (double object_angle : model.reachable.spread(count)) turns.push_back(wrap_angle(-object_angle));
  } else {
    for (int k = 0; k < count; ++k) turns.push_back(wrap_angle(2.0 * kPi * k / count));
  }
  std::vector<Se2> starts;
  for (double phi : turns) {
    // Turn by phi about the observed centroid, then move it onto the model centroid.
    const Se2 turn{0.0, 0.0, phi};
    const Eigen::Vector2d t = model.centroid_m - turn.apply(c);
    starts.push_back({t.x(), t.y(), phi});
  }
  return starts;
}

PoseEstimate infer_icp(const IcpModel& model, const std::vector<ObservedGrasp>& grasps) {
  PoseEstimate est;
  est.score_name = "mean_residual_cm";
  std::vector<Observation> cloud;
  for (const auto& g : grasps) {
    for (const auto& o : g.observations) cloud.push_back(transformed(o, g.to_common));
  }
  est.observation_count = static_cast<int>(cloud.size());
  if (cloud.empty() || model.size() == 0) return est;
  std::vector<PoseMode> ends;
  const auto starts = icp_starts(model, cloud);
  for (const Se2& s : starts) {
    const IcpAlignment al = icp_align(model, cloud, s);
    ends.push_back({al.hand_to_object.inverse(), al.mean_distance_cm, 1});
  }
  std::stable_sort(ends.begin(), ends.end(),
                   [](const PoseMode& x, const PoseMode& y) { return x.score < y.score; });
  const IcpParams& p = model.params;
  for (const auto& e : ends) {
    bool merged = false;
    for (auto& m : est.modes) {
      const double dp = (m.pose.translation() - e.pose.translation()).norm();
      const double dt = std::abs(angle_diff(m.pose.theta, e.pose.theta));
      if (dp < p.merge_position_m && dt < p.merge_angle_rad) {
        ++m.support;
        merged = true;
        break;
      }
    }
    if (!merged) est.modes.push_back(e);
  }
  for (auto& m : est.modes) {
    m.weight = static_cast<double>(m.support) / static_cast<double>(starts.size());
    m.covariance = icp_pose_covariance(model, cloud, m.pose.inverse());
  }
  model.reachable.rank(est.modes);
  est.valid = true;
  est.pose = est.modes.front().pose;
  return est;
}

}  // namespace tactus::localization
