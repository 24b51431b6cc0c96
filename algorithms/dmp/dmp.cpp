#include "algorithms/dmp/dmp.hpp"

#include <cmath>
#include <string>

#include "algorithms/common/error.hpp"

namespace tactus::dmp {

namespace {

void require_finite(const Eigen::MatrixXd& m, const std::string& what) {
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    for (Eigen::Index c = 0; c < m.cols(); ++c) {
      if (!std::isfinite(m(r, c))) {
        throw InputError("DMP " + what + ": entry (" + std::to_string(r) + ", " + std::to_string(c) +
                         ") is not finite");
      }
    }
  }
}

void require_size(const Eigen::VectorXd& v, Eigen::Index n, const std::string& what) {
  if (v.size() != n) {
    throw InputError("DMP " + what + ": " + std::to_string(v.size()) + " values for a DMP of " +
                     std::to_string(n) + " dimensions");
  }
}

}  // namespace

Dmp::Dmp(CanonicalSystem canonical, DmpGains gains, KernelBasis basis, Eigen::MatrixXd weights,
         Eigen::VectorXd demo_start, Eigen::VectorXd demo_goal, std::vector<bool> goal_scaling,
         double demo_duration_s)
    : canonical_(canonical),
      gains_(gains),
      basis_(std::move(basis)),
      weights_(std::move(weights)),
      demo_start_(std::move(demo_start)),
      demo_goal_(std::move(demo_goal)),
      goal_scaling_(std::move(goal_scaling)),
      demo_duration_s_(demo_duration_s) {
  if (weights_.cols() < 1) throw InputError("DMP weights: need at least one dimension");
  if (weights_.rows() != basis_.size()) {
    throw InputError("DMP weights: " + std::to_string(weights_.rows()) + " rows for " +
                     std::to_string(basis_.size()) + " kernels");
  }
  require_finite(weights_, "weights");
  require_size(demo_start_, dims(), "start");
  require_size(demo_goal_, dims(), "goal");
  require_finite(demo_start_, "start");
  require_finite(demo_goal_, "goal");
  if (static_cast<Eigen::Index>(goal_scaling_.size()) != dims()) {
    throw InputError("DMP goal_scaling: " + std::to_string(goal_scaling_.size()) +
                     " flags for a DMP of " + std::to_string(dims()) + " dimensions");
  }
  for (Eigen::Index d = 0; d < dims(); ++d) {
    if (goal_scaling_[static_cast<std::size_t>(d)] && !(demo_goal_[d] != demo_start_[d])) {
      throw InputError("DMP goal_scaling: dimension " + std::to_string(d) +
                       " cannot scale with its goal: its demonstrated start equals its goal");
    }
  }
  if (!(demo_duration_s_ > 0.0) || !std::isfinite(demo_duration_s_)) {
    throw InputError("DMP demo duration must be a positive number of seconds");
  }
  if (!(canonical_.alpha_z > 0.0) || !std::isfinite(canonical_.alpha_z)) {
    throw InputError("DMP alpha_z must be a positive finite number");
  }
  if (!(gains_.alpha_x > 0.0) || !(gains_.beta_x > 0.0) || !std::isfinite(gains_.alpha_x) ||
      !std::isfinite(gains_.beta_x)) {
    throw InputError("DMP gains alpha_x and beta_x must be positive finite numbers");
  }
}

DmpExecution Dmp::execution() const {
  DmpExecution e;
  e.start = demo_start_;
  e.start_velocity = Eigen::VectorXd::Zero(dims());
  e.goal = demo_goal_;
  e.amplitude = Eigen::VectorXd::Ones(dims());
  e.tau = demo_tau();
  return e;
}

DmpExecution Dmp::execution(const Eigen::VectorXd& start, const Eigen::VectorXd& goal, double tau) const {
  require_size(start, dims(), "start");
  require_size(goal, dims(), "goal");
  require_finite(start, "start");
  require_finite(goal, "goal");
  DmpExecution e;
  e.start = start;
  e.start_velocity = Eigen::VectorXd::Zero(dims());
  e.goal = goal;
  e.amplitude = Eigen::VectorXd::Ones(dims());
  for (Eigen::Index d = 0; d < dims(); ++d) {
    // goal_scaling is only set by the fit when the demonstrated displacement is large enough for
    // the ratio to be meaningful, so the division is safe.
    if (goal_scaling_[static_cast<std::size_t>(d)]) {
      e.amplitude[d] = (goal[d] - start[d]) / (demo_goal_[d] - demo_start_[d]);
    }
  }
  e.tau = tau;
  return e;
}

bool shares_phase(const Dmp& a, const Dmp& b) {
  // Durations are compared with a tolerance: a sensory DMP fitted from the same recordings may
  // have computed its mean duration in another order.
  return a.canonical().alpha_z == b.canonical().alpha_z && a.basis() == b.basis() &&
         std::abs(a.demo_duration_s() - b.demo_duration_s()) <= 1e-9 * a.demo_duration_s();
}

}  // namespace tactus::dmp
