#pragma once
// DMPs with perceptual coupling (section 3.2): a multi-dimensional motion DMP and the DMP of the
// desired sensory trajectory y_bar, driven by one canonical system, with the feedback term
//   sum_j [ sum_i psi_i(z) w_hat_ij z / sum_i psi_i(z) ] (y_bar_j - y_j)
// added to each motion dimension's forcing function (inside the factor tau a of section 3.1).
//
// Typical closed loop (an episode at a fixed control rate):
//   CoupledDmp skill(motion, sensory, FeedbackWeights(m, 2, 3));
//   skill.set_phase_weights(theta, phase_map);        // between episodes
//   auto state = skill.start(motion.execution(), 0.001);
//   while (state.t_s < T) {
//     y = project(tactile frame);                     // 2 PCA components
//     skill.step(y, state);                           // no allocation
//     command(state.position, state.velocity);
//   }
#include <Eigen/Core>

#include "algorithms/dmp/dmp.hpp"
#include "algorithms/dmp/feedback_weights.hpp"
#include "algorithms/dmp/phase_map.hpp"

namespace tactus::dmp {

struct CoupledDmpState {
  double t_s = 0.0;
  double z = 1.0;                            // the shared phase
  Eigen::VectorXd position;                  // motion, D values
  Eigen::VectorXd velocity;                  // D
  Eigen::VectorXd acceleration;              // D, used by the last step
  Eigen::VectorXd feedback_forcing;          // D, the coupling term of the last step
  Eigen::VectorXd desired_sensation;         // y_bar, n values, at the current phase
  Eigen::VectorXd desired_sensation_rate;    // d y_bar / dt
  Eigen::VectorXd desired_sensation_accel;   // d2 y_bar / dt2 used by the last step
};

class CoupledDmp {
 public:
  // Throws InputError unless the two DMPs share their phase (same alpha_z, kernels and
  // demonstrated duration, see shares_phase) and the feedback weights have the motion DMP's kernels,
  // the sensory DMP's dimensions as sensed dimensions and the motion DMP's as motion dimensions.
  CoupledDmp(Dmp motion, Dmp sensory, FeedbackWeights feedback);

  [[nodiscard]] const Dmp& motion() const { return motion_; }
  [[nodiscard]] const Dmp& sensory() const { return sensory_; }
  [[nodiscard]] const FeedbackWeights& feedback() const { return feedback_; }
  [[nodiscard]] Eigen::Index motion_dims() const { return motion_.dims(); }
  [[nodiscard]] Eigen::Index sensed_dims() const { return sensory_.dims(); }

  // Replace the feedback weights (same shape; real-time safe) or set them from phase weights theta
  // (w_hat_ij = theta_js / c_i, layout in FeedbackWeights::phase_weight_index; real-time safe).
  void set_feedback(const FeedbackWeights& feedback);
  void set_phase_weights(const Eigen::Ref<const Eigen::VectorXd>& theta, const PhaseMap& phases);

  // Starts an episode with the given motion execution and control step. The sensory DMP runs its
  // demonstrated start and goal at the same tau (the second form lets a caller choose them; its
  // tau must equal the motion's). Checks sizes and the step (see check_step). Allocates the state.
  [[nodiscard]] CoupledDmpState start(const DmpExecution& motion, double dt_s);
  [[nodiscard]] CoupledDmpState start(const DmpExecution& motion, const DmpExecution& sensory, double dt_s);

  // Advances the state by one control step given the sensed vector y (n values), compared with
  // the state's desired_sensation (y_bar at the current phase). Scheme as in DmpStepper. Throws
  // InputError when y has the wrong size or a non-finite entry (the state is then unchanged).
  // Real-time: allocates nothing.
  void step(const Eigen::Ref<const Eigen::VectorXd>& sensed, CoupledDmpState& state);

  [[nodiscard]] double dt_s() const { return dt_s_; }

 private:
  Dmp motion_;
  Dmp sensory_;
  FeedbackWeights feedback_;
  DmpExecution motion_exec_;
  DmpExecution sensory_exec_;
  double dt_s_ = 0.0;
  double decay_ = 1.0;
  bool started_ = false;
  // Workspace of step(), sized once.
  Eigen::VectorXd phi_;
  Eigen::VectorXd motion_forcing_;
  Eigen::VectorXd sensory_forcing_;
  Eigen::VectorXd gains_;  // z * phi^T w_hat, one per (motion, sensed) pair
};

}  // namespace tactus::dmp
