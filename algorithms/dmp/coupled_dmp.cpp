#include "algorithms/dmp/coupled_dmp.hpp"

#include <cmath>
#include <string>

#include "algorithms/common/error.hpp"
#include "algorithms/dmp/dmp_rollout.hpp"

namespace tactus::dmp {

CoupledDmp::CoupledDmp(Dmp motion, Dmp sensory, FeedbackWeights feedback)
    : motion_(std::move(motion)), sensory_(std::move(sensory)), feedback_(std::move(feedback)) {
  if (!shares_phase(motion_, sensory_)) {
    throw InputError(
        "coupled DMP: the motion and sensory DMPs do not share their phase (alpha_z, kernel centres and "
        "widths, and demonstrated duration must be equal; fit both from the same recordings with the "
        "same options)");
  }
  if (feedback_.kernels() != motion_.kernels() || feedback_.sensed_dims() != sensory_.dims() ||
      feedback_.motion_dims() != motion_.dims()) {
    throw InputError("coupled DMP: feedback weights are " + std::to_string(feedback_.kernels()) + " kernels x " +
                     std::to_string(feedback_.sensed_dims()) + " sensed x " +
                     std::to_string(feedback_.motion_dims()) + " motion dims; the DMPs need " +
                     std::to_string(motion_.kernels()) + " x " + std::to_string(sensory_.dims()) + " x " +
                     std::to_string(motion_.dims()));
  }
  phi_.setZero(motion_.kernels());
  motion_forcing_.setZero(motion_.dims());
  sensory_forcing_.setZero(sensory_.dims());
  gains_.setZero(motion_.dims() * sensory_.dims());
}

void CoupledDmp::set_feedback(const FeedbackWeights& feedback) {
  if (feedback.kernels() != feedback_.kernels() || feedback.sensed_dims() != feedback_.sensed_dims() ||
      feedback.motion_dims() != feedback_.motion_dims()) {
    throw InputError("coupled DMP: new feedback weights have another shape than the old ones");
  }
  feedback_ = feedback;  // same shape: Eigen reuses the storage
}

void CoupledDmp::set_phase_weights(const Eigen::Ref<const Eigen::VectorXd>& theta, const PhaseMap& phases) {
  feedback_.set_phase_weights(theta, phases, motion_.basis());
}

CoupledDmpState CoupledDmp::start(const DmpExecution& motion, double dt_s) {
  DmpExecution sensory = sensory_.execution();
  sensory.tau = motion.tau;
  return start(motion, sensory, dt_s);
}

CoupledDmpState CoupledDmp::start(const DmpExecution& motion, const DmpExecution& sensory, double dt_s) {
  check_execution(motion, motion_.dims(), "coupled DMP motion");
  check_execution(sensory, sensory_.dims(), "coupled DMP sensory");
  if (motion.tau != sensory.tau) {
    throw InputError("coupled DMP: the sensory trajectory must run at the motion's tau (" +
                     std::to_string(motion.tau) + "), not " + std::to_string(sensory.tau));
  }
  check_step(motion_.gains(), motion.tau, dt_s);
  check_step(sensory_.gains(), motion.tau, dt_s);
  motion_exec_ = motion;
  sensory_exec_ = sensory;
  dt_s_ = dt_s;
  decay_ = motion_.canonical().decay_per_step(motion.tau, dt_s);
  started_ = true;
  CoupledDmpState s;
  s.position = motion.start;
  s.velocity = motion.start_velocity;
  if (s.velocity.size() == 0) s.velocity.setZero(motion_.dims());
  s.acceleration = Eigen::VectorXd::Zero(motion_.dims());
  s.feedback_forcing = Eigen::VectorXd::Zero(motion_.dims());
  s.desired_sensation = sensory.start;
  s.desired_sensation_rate = sensory.start_velocity;
  if (s.desired_sensation_rate.size() == 0) s.desired_sensation_rate.setZero(sensory_.dims());
  s.desired_sensation_accel = Eigen::VectorXd::Zero(sensory_.dims());
  return s;
}

void CoupledDmp::step(const Eigen::Ref<const Eigen::VectorXd>& sensed, CoupledDmpState& s) {
  if (!started_) throw InputError("coupled DMP: step() before start()");
  const Eigen::Index n = sensory_.dims();
  if (sensed.size() != n) throw InputError("coupled DMP: the sensed vector has the wrong size");
  if (!sensed.allFinite()) throw InputError("coupled DMP: the sensed vector has a non-finite entry");
  const Eigen::Index d_m = motion_.dims();
  if (s.position.size() != d_m || s.velocity.size() != d_m || s.acceleration.size() != d_m ||
      s.feedback_forcing.size() != d_m || s.desired_sensation.size() != n ||
      s.desired_sensation_rate.size() != n || s.desired_sensation_accel.size() != n) {
    throw InputError("coupled DMP: the state was not made by start() of this DMP");
  }

  const ActiveKernels active = motion_.basis().normalized_activations(s.z, phi_);
  motion_.forcing(s.z, phi_, active, motion_forcing_);
  sensory_.forcing(s.z, phi_, active, sensory_forcing_);
  gains_.noalias() = feedback_.matrix().middleRows(active.first, active.count).transpose() *
                     phi_.segment(active.first, active.count);
  gains_ *= s.z;
  for (Eigen::Index d = 0; d < motion_.dims(); ++d) {
    double fb = 0.0;
    for (Eigen::Index j = 0; j < n; ++j) fb += gains_[d * n + j] * (s.desired_sensation[j] - sensed[j]);
    s.feedback_forcing[d] = fb;
    motion_forcing_[d] += fb;
  }
  transformation_step(motion_.gains(), motion_exec_.tau, motion_exec_.goal, motion_exec_.amplitude,
                      motion_forcing_, dt_s_, s.position, s.velocity, s.acceleration);
  transformation_step(sensory_.gains(), sensory_exec_.tau, sensory_exec_.goal, sensory_exec_.amplitude,
                      sensory_forcing_, dt_s_, s.desired_sensation, s.desired_sensation_rate,
                      s.desired_sensation_accel);
  s.z *= decay_;
  s.t_s += dt_s_;
}

}  // namespace tactus::dmp
