#pragma once
// Episodic relative entropy policy search (section 3.5): one update of a Gaussian search
// distribution from N episodes (theta_i, R_i), keeping the KL divergence between the sample weights
// and the old (uniform, sample-based) distribution at most epsilon.
#include <Eigen/Core>

#include "algorithms/learning/gaussian_policy.hpp"

namespace tactus::learning {

struct RepsOptions {
  double epsilon = 0.5;  // KL bound, > 0
  // Covariance floor of the new policy (see floor_covariance): eigenvalues below
  // max(cov_floor_relative * largest, cov_floor_absolute) are raised to it, so the policy stays
  // symmetric positive definite even when few samples carry the weight (N <= dims, or greedy).
  double cov_floor_relative = 1e-9;
  double cov_floor_absolute = 1e-12;
  // The temperature is solved until |kl - epsilon| <= kl_tolerance * epsilon.
  double kl_tolerance = 1e-10;
};

struct RepsUpdate {
  // Temperature eta of d_i = exp(R_i / eta). 0 when the bound is inactive: epsilon is at least the
  // largest KL any weighting can reach, log(N / number of samples tied at the best reward); the
  // dual is then minimized at eta -> 0 and the weights are uniform over the best samples (all
  // samples when every reward is equal).
  double eta = 0.0;
  double kl = 0.0;     // achieved KL(weights || uniform) = sum_i p_i log(N p_i)
  double dual = 0.0;   // g(eta) (its limit max R at eta = 0)
  bool bound_active = false;
  int iterations = 0;  // of the temperature solver
  Eigen::VectorXd weights;       // p_i = d_i / sum_k d_k
  double effective_samples = 0;  // 1 / sum p_i^2
  Eigen::VectorXd mean;          // sum p_i theta_i
  Eigen::MatrixXd cov;           // sum p_i (theta_i - mean)(theta_i - mean)^T, then floored
  int floored_eigenvalues = 0;   // how many eigenvalues the floor raised (0: cov is exact)

  [[nodiscard]] GaussianPolicy policy() const { return GaussianPolicy(mean, cov); }
};

// The sample-based dual g(eta) = eta epsilon + eta log((1/N) sum_i exp(R_i / eta)), evaluated as
// eta epsilon + R_max + eta log((1/N) sum_i exp((R_i - R_max) / eta)) so no exponential overflows.
// It is convex in eta > 0 and dg/deta = epsilon - KL(p_eta || uniform).
[[nodiscard]] double reps_dual(double eta, const Eigen::VectorXd& rewards, double epsilon);

// Normalized weights p_i = exp((R_i - R_max) / eta) / sum_k exp((R_k - R_max) / eta), eta > 0.
[[nodiscard]] Eigen::VectorXd reps_weights(const Eigen::VectorXd& rewards, double eta);

// One REPS update. samples: N x dims (one episode's parameters per row); rewards: N values.
// Minimizes the dual by finding the root of its derivative, KL(p_eta) = epsilon, with a
// bracketed Newton iteration on log eta (falling back to bisection whenever Newton would leave
// the bracket); rewards are normalized by their spread first so the solver is scale-free.
// Then the weighted maximum-likelihood mean and covariance with the normalized weights exactly as
// in section 3.5 (no bias correction), the covariance floored as in RepsOptions.
// Throws InputError for fewer than 2 samples, mismatched sizes, a non-finite reward or
// parameter (naming the sample), or a bad option.
[[nodiscard]] RepsUpdate reps_update(const Eigen::MatrixXd& samples, const Eigen::VectorXd& rewards,
                                     const RepsOptions& options);

}  // namespace tactus::learning
