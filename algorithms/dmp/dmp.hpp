#pragma once
// A trained multi-dimensional DMP (section 3.1): one transformation system per dimension, all
// driven by one canonical system and one kernel basis, with forcing weights learned by imitation
// (see dmp_fit.hpp). The same class encodes the desired sensory trajectory of section 3.2.
#include <Eigen/Core>
#include <vector>

#include "algorithms/dmp/canonical_system.hpp"
#include "algorithms/dmp/kernel_basis.hpp"
#include "algorithms/dmp/transformation_system.hpp"

namespace tactus::dmp {

// How one execution of a DMP is parametrized.
struct DmpExecution {
  Eigen::VectorXd start;           // x1 at t = 0
  Eigen::VectorXd start_velocity;  // dx1/dt at t = 0 (empty or zeros: at rest)
  Eigen::VectorXd goal;            // g
  Eigen::VectorXd amplitude;       // a, per dimension (see Dmp::execution)
  double tau = 1.0;                // 1/s; the movement lasts about 1/tau seconds (z(1/tau) = 0.01)
};

class Dmp {
 public:
  // weights: kernels x dims. goal_scaling[d]: whether dimension d's forcing scales with its
  // start-to-goal displacement (see execution()). demo_duration_s > 0 sets the default tau.
  // Throws InputError when the sizes disagree or a value is not finite.
  Dmp(CanonicalSystem canonical, DmpGains gains, KernelBasis basis, Eigen::MatrixXd weights,
      Eigen::VectorXd demo_start, Eigen::VectorXd demo_goal, std::vector<bool> goal_scaling,
      double demo_duration_s);

  [[nodiscard]] Eigen::Index dims() const { return weights_.cols(); }
  [[nodiscard]] Eigen::Index kernels() const { return weights_.rows(); }
  [[nodiscard]] const CanonicalSystem& canonical() const { return canonical_; }
  [[nodiscard]] const DmpGains& gains() const { return gains_; }
  [[nodiscard]] const KernelBasis& basis() const { return basis_; }
  [[nodiscard]] const Eigen::MatrixXd& weights() const { return weights_; }
  [[nodiscard]] const Eigen::VectorXd& demo_start() const { return demo_start_; }
  [[nodiscard]] const Eigen::VectorXd& demo_goal() const { return demo_goal_; }
  [[nodiscard]] const std::vector<bool>& goal_scaling() const { return goal_scaling_; }
  [[nodiscard]] double demo_duration_s() const { return demo_duration_s_; }
  [[nodiscard]] double demo_tau() const { return 1.0 / demo_duration_s_; }

  // The demonstrated movement: demo start and goal, tau = 1 / demo duration, amplitude 1.
  [[nodiscard]] DmpExecution execution() const;
  // A new start, goal and tau. Amplitude rule: for a dimension with goal_scaling,
  // a = (goal - start) / (demo_goal - demo_start), so the whole movement stretches with the new
  // displacement (and collapses to a plain spring to the goal when start == goal: a = 0, no NaN);
  // for the other dimensions a = 1: the demonstrated shape is kept and only shifted (used for
  // movements that return near their start, where the ratio would amplify a tiny displacement).
  // Throws InputError on size mismatch or non-finite values; tau is checked by check_step.
  [[nodiscard]] DmpExecution execution(const Eigen::VectorXd& start, const Eigen::VectorXd& goal,
                                       double tau) const;

  // f(z) = sum_i psi_i(z) w_i z / sum_i psi_i(z) for every dimension, given the normalized
  // activations phi = basis().normalized_activations(z) and the range of kernels it returned
  // (entries of phi outside it are zero). Real-time: allocates nothing.
  void forcing(double z, const Eigen::VectorXd& phi, ActiveKernels active, Eigen::VectorXd& f) const {
    f.noalias() = weights_.middleRows(active.first, active.count).transpose() * phi.segment(active.first, active.count);
    f *= z;
  }
  void forcing(double z, const Eigen::VectorXd& phi, Eigen::VectorXd& f) const {
    forcing(z, phi, ActiveKernels{0, kernels()}, f);
  }

 private:
  CanonicalSystem canonical_;
  DmpGains gains_;
  KernelBasis basis_;
  Eigen::MatrixXd weights_;
  Eigen::VectorXd demo_start_;
  Eigen::VectorXd demo_goal_;
  std::vector<bool> goal_scaling_;
  double demo_duration_s_;
};

// True when both DMPs read the same phase through the same kernels, so one can be coupled to the
// other or both driven by one canonical system.
[[nodiscard]] bool shares_phase(const Dmp& a, const Dmp& b);

}  // namespace tactus::dmp
