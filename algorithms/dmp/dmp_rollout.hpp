#pragma once
// Running a DMP forward in time with a fixed step: the uncoupled stepper and offline rollouts.
#include <Eigen/Core>

#include "algorithms/dmp/dmp.hpp"

namespace tactus::dmp {

struct DmpState {
  double t_s = 0.0;
  double z = 1.0;                // phase
  Eigen::VectorXd position;      // x1
  Eigen::VectorXd velocity;      // dx1/dt = tau x2
  Eigen::VectorXd acceleration;  // d2x1/dt2 used by the last step (0 before the first)
};

// Integration scheme (shared with CoupledDmp): per step of dt, the forcing is evaluated at the
// current phase z and held for the step (zero-order hold); velocity and position advance by
// semi-implicit Euler (velocity first, position with the new velocity); the phase advances by
// its exact solution z <- z exp(-tau alpha_z dt). First order in dt; stable for
// dt <= 1 / (tau alpha_x), which the constructor enforces.
class DmpStepper {
 public:
  // Copies the DMP; checks the execution's sizes and the step. Allocates.
  DmpStepper(Dmp dmp, DmpExecution execution, double dt_s);

  [[nodiscard]] DmpState initial_state() const;
  // Real-time: allocates nothing.
  void step(DmpState& state);

  [[nodiscard]] const Dmp& dmp() const { return dmp_; }
  [[nodiscard]] const DmpExecution& execution() const { return execution_; }
  [[nodiscard]] double dt_s() const { return dt_s_; }

 private:
  Dmp dmp_;
  DmpExecution execution_;
  double dt_s_;
  double decay_;  // exact phase factor per step
  Eigen::VectorXd phi_;
  Eigen::VectorXd forcing_;
};

struct Trajectory {
  Eigen::VectorXd times_s;       // n
  Eigen::VectorXd phase;         // n
  Eigen::MatrixXd positions;     // n x dims
  Eigen::MatrixXd velocities;    // n x dims
  Eigen::MatrixXd accelerations; // n x dims: the acceleration at sample k (the one the step from
                                 // k to k + 1 used)
};

// Samples t = 0, dt, 2 dt, ... up to duration_s (the last sample at round(duration/dt) steps).
// Throws InputError for a bad step, a negative duration or more than 10^7 samples.
Trajectory rollout(const Dmp& dmp, const DmpExecution& execution, double dt_s, double duration_s);

// Checks that an execution fits a DMP of `dims` dimensions (sizes, finite values, tau > 0).
void check_execution(const DmpExecution& execution, Eigen::Index dims, const char* what);

}  // namespace tactus::dmp
