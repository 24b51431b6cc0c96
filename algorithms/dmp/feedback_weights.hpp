#pragma once
// The perceptual-coupling weights w_hat_ij of section 3.2, one set per motion dimension, on the
// same kernels as the forcing function (m = k, psi_hat = psi), and their phase parametrization of
// section 3.3.2 (w_hat_ij = theta_js / c_i for the kernels i of phase s).
#include <Eigen/Core>

#include "algorithms/dmp/kernel_basis.hpp"
#include "algorithms/dmp/phase_map.hpp"

namespace tactus::dmp {

class FeedbackWeights {
 public:
  // All zero: the coupled DMP then moves exactly like the uncoupled one.
  FeedbackWeights(Eigen::Index kernels, Eigen::Index sensed_dims, Eigen::Index motion_dims);
  // w_hat: kernels x (motion_dims * sensed_dims), column d * sensed_dims + j holds w_hat_.j of
  // motion dimension d. Throws InputError on a size mismatch or non-finite entry.
  FeedbackWeights(Eigen::MatrixXd w_hat, Eigen::Index sensed_dims, Eigen::Index motion_dims);

  [[nodiscard]] Eigen::Index kernels() const { return w_hat_.rows(); }
  [[nodiscard]] Eigen::Index sensed_dims() const { return sensed_dims_; }
  [[nodiscard]] Eigen::Index motion_dims() const { return motion_dims_; }
  [[nodiscard]] const Eigen::MatrixXd& matrix() const { return w_hat_; }
  [[nodiscard]] double at(Eigen::Index kernel, Eigen::Index sensed, Eigen::Index motion) const {
    return w_hat_(kernel, motion * sensed_dims_ + sensed);
  }
  double& at(Eigen::Index kernel, Eigen::Index sensed, Eigen::Index motion) {
    return w_hat_(kernel, motion * sensed_dims_ + sensed);
  }

  // Layout of the phase weight vector theta (what REPS optimizes): entry
  // (motion * sensed_dims + sensed) * phases + phase. For the scraping skill (3 motion
  // dimensions x 2 principal components x 3 phases) that is 18 weights, x-pc1-phases first.
  [[nodiscard]] static Eigen::Index phase_weight_count(Eigen::Index sensed_dims, Eigen::Index motion_dims,
                                                       int phases) {
    return sensed_dims * motion_dims * phases;
  }
  [[nodiscard]] static Eigen::Index phase_weight_index(Eigen::Index motion, Eigen::Index sensed, int phase,
                                                       Eigen::Index sensed_dims, int phases) {
    return (motion * sensed_dims + sensed) * phases + phase;
  }

  // Sets w_hat_ij = theta_js / c_i for every kernel i of phase s, 0 for kernels without a phase.
  // Real-time safe (allocates nothing), so a runner may change theta between episodes freely.
  // Throws InputError when theta, the phase map or the basis do not match these weights.
  void set_phase_weights(const Eigen::Ref<const Eigen::VectorXd>& theta, const PhaseMap& phases,
                         const KernelBasis& basis);
  [[nodiscard]] static FeedbackWeights from_phase_weights(const Eigen::Ref<const Eigen::VectorXd>& theta,
                                                          const PhaseMap& phases, const KernelBasis& basis,
                                                          Eigen::Index sensed_dims, Eigen::Index motion_dims);

 private:
  Eigen::MatrixXd w_hat_;
  Eigen::Index sensed_dims_;
  Eigen::Index motion_dims_;
};

}  // namespace tactus::dmp
