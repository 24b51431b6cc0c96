#include "algorithms/learning/reps.hpp"

#include <cmath>
#include <string>

#include "algorithms/common/error.hpp"

namespace tactus::learning {

namespace {

// KL(p_eta || uniform) and the variance of x / eta under p_eta, for x = (R - R_max) / spread in
// [-1, 0] and the normalized temperature eta.
struct KlAt {
  double kl;
  double variance;
};

KlAt kl_at(const Eigen::VectorXd& x, double eta) {
  const double n = static_cast<double>(x.size());
  double sum = 0.0, first = 0.0, second = 0.0;
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const double e = x[i] / eta;
    const double w = std::exp(e);
    if (w == 0.0) continue;  // underflowed: contributes nothing (and 0 * inf would be NaN)
    sum += w;
    first += w * e;
    second += w * e * e;
  }
  const double mean_e = first / sum;
  return {mean_e - std::log(sum) + std::log(n), std::max(second / sum - mean_e * mean_e, 0.0)};
}

void check_inputs(const Eigen::MatrixXd& samples, const Eigen::VectorXd& rewards, const RepsOptions& o) {
  if (!(o.epsilon > 0.0) || !std::isfinite(o.epsilon)) {
    throw InputError("REPS: epsilon must be a positive number (the KL bound)");
  }
  if (!(o.cov_floor_relative >= 0.0 && o.cov_floor_relative < 1.0) || !(o.cov_floor_absolute > 0.0) ||
      !std::isfinite(o.cov_floor_absolute)) {
    throw InputError("REPS: the covariance floor needs 0 <= relative < 1 and absolute > 0");
  }
  if (!(o.kl_tolerance > 0.0 && o.kl_tolerance < 1.0)) throw InputError("REPS: kl_tolerance must lie in (0, 1)");
  if (rewards.size() < 2) {
    throw InputError("REPS: " + std::to_string(rewards.size()) + (rewards.size() == 1 ? " sample" : " samples") +
                     "; an update needs at least 2 (a covariance cannot be estimated from one)");
  }
  if (samples.rows() != rewards.size()) {
    throw InputError("REPS: " + std::to_string(samples.rows()) + " parameter rows for " +
                     std::to_string(rewards.size()) + " rewards");
  }
  if (samples.cols() < 1) throw InputError("REPS: the samples have no parameters");
  for (Eigen::Index i = 0; i < rewards.size(); ++i) {
    if (!std::isfinite(rewards[i])) {
      throw InputError("REPS: sample " + std::to_string(i + 1) + ": reward is not finite");
    }
    for (Eigen::Index j = 0; j < samples.cols(); ++j) {
      if (!std::isfinite(samples(i, j))) {
        throw InputError("REPS: sample " + std::to_string(i + 1) + ": theta_" + std::to_string(j + 1) +
                         " is not finite");
      }
    }
  }
}

// sum_i p_i log(N p_i), with 0 log 0 = 0.
double kl_from_uniform(const Eigen::VectorXd& p) {
  const double n = static_cast<double>(p.size());
  double kl = 0.0;
  for (Eigen::Index i = 0; i < p.size(); ++i) {
    if (p[i] > 0.0) kl += p[i] * std::log(n * p[i]);
  }
  return kl;
}

}  // namespace

double reps_dual(double eta, const Eigen::VectorXd& rewards, double epsilon) {
  const double r_max = rewards.maxCoeff();
  const double mean_exp = ((rewards.array() - r_max) / eta).exp().mean();
  return eta * epsilon + r_max + eta * std::log(mean_exp);
}

Eigen::VectorXd reps_weights(const Eigen::VectorXd& rewards, double eta) {
  const double r_max = rewards.maxCoeff();
  Eigen::VectorXd w = ((rewards.array() - r_max) / eta).exp().matrix();
  return w / w.sum();
}

RepsUpdate reps_update(const Eigen::MatrixXd& samples, const Eigen::VectorXd& rewards,
                       const RepsOptions& options) {
  check_inputs(samples, rewards, options);
  const Eigen::Index n = rewards.size();
  const double r_max = rewards.maxCoeff();
  const double spread = r_max - rewards.minCoeff();
  if (!std::isfinite(spread)) throw InputError("REPS: the reward range overflows a double");
  const double eps = options.epsilon;
  // Rewards relative to the best, in units of their spread: x in [-1, 0], and eta / spread is the
  // solver's variable, which makes it independent of the rewards' offset and scale.
  const Eigen::VectorXd x =
      spread > 0.0 ? Eigen::VectorXd((rewards.array() - r_max) / spread) : Eigen::VectorXd::Zero(n);
  const Eigen::Index best = (x.array() == 0.0).count();
  const double kl_max = std::log(static_cast<double>(n) / static_cast<double>(best));
  const auto f = [&](double u) { return kl_at(x, std::exp(u)); };
  constexpr double kLowestLogEta = -700.0;  // exp(-745) underflows

  RepsUpdate out;
  bool active = spread > 0.0 && eps < kl_max;
  double lo = 0.0, hi = 0.0;
  if (active) {
    // Bracket the root of KL(e^u) - eps; KL falls monotonically from kl_max (u -> -inf) to 0.
    while (f(hi).kl > eps) hi += 2.0;
    while (lo > kLowestLogEta && f(lo).kl < eps) lo -= 2.0;
    active = f(lo).kl >= eps;  // else eps is within rounding of kl_max: treat as inactive
  }
  if (!active) {
    // Inactive bound: the greedy limit eta -> 0, uniform weights over the best samples.
    out.weights = (x.array() == 0.0).cast<double>().matrix() / static_cast<double>(best);
    out.eta = 0.0;
    out.dual = r_max;
    out.bound_active = false;
  } else {
    double u = 0.5 * (lo + hi);
    int it = 0;
    for (; it < 500; ++it) {
      const KlAt k = f(u);
      const double g = k.kl - eps;
      if (std::abs(g) <= options.kl_tolerance * eps) break;
      if (g > 0.0) lo = u; else hi = u;  // KL too large: raise the temperature
      const double slope = -k.variance;  // dKL/du
      double next = slope < 0.0 ? u - g / slope : 0.5 * (lo + hi);
      if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
      if (next == u || hi - lo <= 1e-15 * (1.0 + std::abs(u))) break;
      u = next;
    }
    out.iterations = it + 1;
    out.eta = spread * std::exp(u);
    out.weights = reps_weights(rewards, out.eta);
    out.dual = reps_dual(out.eta, rewards, eps);
    out.bound_active = true;
  }
  out.kl = kl_from_uniform(out.weights);
  out.effective_samples = 1.0 / out.weights.squaredNorm();
  out.mean = samples.transpose() * out.weights;
  const Eigen::MatrixXd centred = samples.rowwise() - out.mean.transpose();
  out.cov = centred.transpose() * out.weights.asDiagonal() * centred;
  out.floored_eigenvalues = floor_covariance(out.cov, options.cov_floor_relative, options.cov_floor_absolute);
  return out;
}

}  // namespace tactus::learning
