#pragma once
// The m Gaussian kernels psi_i(z) = exp(-h_i (z - c_i)^2) of section 3.1, shared by the forcing
// function, the sensory trajectory and the perceptual coupling (m = k, psi_hat = psi, section 3.2).
#include <Eigen/Core>

#include "algorithms/dmp/canonical_system.hpp"

namespace tactus::dmp {

// The kernels whose normalized activation is not zero lie in first .. first + count - 1.
struct ActiveKernels {
  Eigen::Index first = 0;
  Eigen::Index count = 0;
};

class KernelBasis {
 public:
  // Placement rule: the centres are the phases at m evenly spaced times over the movement,
  // c_i = exp(-alpha_z (i-1)/(m-1)) for i = 1..m (c_1 = 1 at the start, c_m = z at t = 1/tau), and
  // each kernel is half its height at the midpoint (in z) to the next centre:
  // h_i = 4 ln 2 / (c_i - c_{i+1})^2, h_m = h_{m-1}. Centres crowd together in z where z changes
  // slowly, so in time every kernel covers about the same stretch and neighbours overlap evenly.
  // One kernel (m = 1) sits at c = 1 with h = 4 ln 2 / (1 - exp(-alpha_z))^2.
  static KernelBasis evenly_in_time(int kernels, const CanonicalSystem& canonical);

  // Explicit centres (in (0, 1]) and widths (> 0); throws InputError naming the bad entry.
  KernelBasis(Eigen::VectorXd centres, Eigen::VectorXd widths);

  [[nodiscard]] Eigen::Index size() const { return centres_.size(); }
  [[nodiscard]] const Eigen::VectorXd& centres() const { return centres_; }
  [[nodiscard]] const Eigen::VectorXd& widths() const { return widths_; }

  // Writes the normalized activations psi_i(z) / sum_k psi_k(z) into out (size() entries, no
  // factor z). Evaluated as exp(-(a_i - a_min)) / sum exp(-(a_k - a_min)) with a_i = h_i (z-c_i)^2,
  // which equals the ratio exactly but cannot divide by zero or overflow for any z: the nearest
  // kernel always contributes 1 to the sum. Kernels more than 36 e-folds below the nearest one are
  // set to 0 (they would change the result by less than 1e-15 relative); the returned range
  // covers every non-zero entry, so products with the weights may skip the rest.
  // Real-time: allocates nothing.
  ActiveKernels normalized_activations(double z, Eigen::Ref<Eigen::VectorXd> out) const;

  friend bool operator==(const KernelBasis& a, const KernelBasis& b) {
    // Sizes first: Eigen's == requires equal sizes (it reads past the shorter vector otherwise).
    return a.centres_.size() == b.centres_.size() && a.widths_.size() == b.widths_.size() &&
           a.centres_ == b.centres_ && a.widths_ == b.widths_;
  }

 private:
  Eigen::VectorXd centres_;
  Eigen::VectorXd widths_;
};

}  // namespace tactus::dmp
