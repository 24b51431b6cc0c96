#include "algorithms/dmp/feedback_weights.hpp"

#include <string>

#include "algorithms/common/error.hpp"

namespace tactus::dmp {

FeedbackWeights::FeedbackWeights(Eigen::Index kernels, Eigen::Index sensed_dims, Eigen::Index motion_dims)
    : FeedbackWeights(Eigen::MatrixXd::Zero(kernels, sensed_dims * motion_dims), sensed_dims, motion_dims) {}

FeedbackWeights::FeedbackWeights(Eigen::MatrixXd w_hat, Eigen::Index sensed_dims, Eigen::Index motion_dims)
    : w_hat_(std::move(w_hat)), sensed_dims_(sensed_dims), motion_dims_(motion_dims) {
  if (sensed_dims_ < 1 || motion_dims_ < 1) {
    throw InputError("feedback weights: need at least one sensed and one motion dimension");
  }
  if (w_hat_.rows() < 1) throw InputError("feedback weights: need at least one kernel");
  if (w_hat_.cols() != sensed_dims_ * motion_dims_) {
    throw InputError("feedback weights: " + std::to_string(w_hat_.cols()) + " columns; expected " +
                     std::to_string(sensed_dims_ * motion_dims_) + " (motion dims " +
                     std::to_string(motion_dims_) + " x sensed dims " + std::to_string(sensed_dims_) + ")");
  }
  if (!w_hat_.allFinite()) throw InputError("feedback weights: an entry is not finite");
}

void FeedbackWeights::set_phase_weights(const Eigen::Ref<const Eigen::VectorXd>& theta,
                                        const PhaseMap& phases, const KernelBasis& basis) {
  if (phases.kernels() != kernels() || basis.size() != kernels()) {
    throw InputError("phase weights: the phase map has " + std::to_string(phases.kernels()) +
                     " kernels and the basis " + std::to_string(basis.size()) + ", the feedback weights " +
                     std::to_string(kernels()));
  }
  const Eigen::Index expected = phase_weight_count(sensed_dims_, motion_dims_, phases.phases());
  if (theta.size() != expected) {
    throw InputError("phase weights: theta has " + std::to_string(theta.size()) + " entries; expected " +
                     std::to_string(expected) + " (motion dims " + std::to_string(motion_dims_) +
                     " x sensed dims " + std::to_string(sensed_dims_) + " x phases " +
                     std::to_string(phases.phases()) + ")");
  }
  if (!theta.allFinite()) throw InputError("phase weights: theta has a non-finite entry");
  for (Eigen::Index i = 0; i < kernels(); ++i) {
    const int s = phases.phase_of(i);
    for (Eigen::Index d = 0; d < motion_dims_; ++d) {
      for (Eigen::Index j = 0; j < sensed_dims_; ++j) {
        at(i, j, d) = s == PhaseMap::kNoPhase
                          ? 0.0
                          : theta[phase_weight_index(d, j, s, sensed_dims_, phases.phases())] / basis.centres()[i];
      }
    }
  }
}

FeedbackWeights FeedbackWeights::from_phase_weights(const Eigen::Ref<const Eigen::VectorXd>& theta,
                                                    const PhaseMap& phases, const KernelBasis& basis,
                                                    Eigen::Index sensed_dims, Eigen::Index motion_dims) {
  FeedbackWeights w(basis.size(), sensed_dims, motion_dims);
  w.set_phase_weights(theta, phases, basis);
  return w;
}

}  // namespace tactus::dmp
