#include "algorithms/dmp/dmp_rollout.hpp"

#include <cmath>
#include <string>

#include "algorithms/common/error.hpp"

namespace tactus::dmp {

void check_execution(const DmpExecution& e, Eigen::Index dims, const char* what) {
  const auto check = [&](const Eigen::VectorXd& v, const char* field) {
    if (v.size() != dims) {
      throw InputError(std::string(what) + " execution: " + field + " has " + std::to_string(v.size()) +
                       " values for a DMP of " + std::to_string(dims) + " dimensions");
    }
    if (!v.allFinite()) throw InputError(std::string(what) + " execution: " + field + " is not finite");
  };
  check(e.start, "start");
  if (e.start_velocity.size() != 0) check(e.start_velocity, "start_velocity");  // empty: at rest
  check(e.goal, "goal");
  check(e.amplitude, "amplitude");
  if (!(e.tau > 0.0) || !std::isfinite(e.tau)) {
    throw InputError(std::string(what) + " execution: tau must be a positive number (1/s)");
  }
}

DmpStepper::DmpStepper(Dmp dmp, DmpExecution execution, double dt_s)
    : dmp_(std::move(dmp)), execution_(std::move(execution)), dt_s_(dt_s) {
  check_execution(execution_, dmp_.dims(), "DMP");
  check_step(dmp_.gains(), execution_.tau, dt_s_);
  decay_ = dmp_.canonical().decay_per_step(execution_.tau, dt_s_);
  phi_.setZero(dmp_.kernels());
  forcing_.setZero(dmp_.dims());
}

DmpState DmpStepper::initial_state() const {
  DmpState s;
  s.t_s = 0.0;
  s.z = 1.0;
  s.position = execution_.start;
  s.velocity = execution_.start_velocity;
  if (s.velocity.size() == 0) s.velocity.setZero(dmp_.dims());
  s.acceleration = Eigen::VectorXd::Zero(dmp_.dims());
  return s;
}

void DmpStepper::step(DmpState& s) {
  const ActiveKernels active = dmp_.basis().normalized_activations(s.z, phi_);
  dmp_.forcing(s.z, phi_, active, forcing_);
  transformation_step(dmp_.gains(), execution_.tau, execution_.goal, execution_.amplitude, forcing_,
                      dt_s_, s.position, s.velocity, s.acceleration);
  s.z *= decay_;
  s.t_s += dt_s_;
}

Trajectory rollout(const Dmp& dmp, const DmpExecution& execution, double dt_s, double duration_s) {
  DmpStepper stepper(dmp, execution, dt_s);
  if (!(duration_s >= 0.0) || !std::isfinite(duration_s)) {
    throw InputError("DMP rollout: duration must be a number of seconds >= 0");
  }
  const double steps_real = std::round(duration_s / dt_s);
  if (steps_real > 1e7) {
    throw InputError("DMP rollout: " + std::to_string(static_cast<long long>(steps_real)) +
                     " steps is too many (at most 10^7); use a larger step or a shorter duration");
  }
  const Eigen::Index steps = static_cast<Eigen::Index>(steps_real);
  const Eigen::Index dims = dmp.dims();
  Trajectory tr;
  tr.times_s.resize(steps + 1);
  tr.phase.resize(steps + 1);
  tr.positions.resize(steps + 1, dims);
  tr.velocities.resize(steps + 1, dims);
  tr.accelerations.resize(steps + 1, dims);
  DmpState s = stepper.initial_state();
  for (Eigen::Index k = 0; k <= steps; ++k) {
    tr.times_s[k] = static_cast<double>(k) * dt_s;  // not accumulated: no drift over long runs
    tr.phase[k] = s.z;
    tr.positions.row(k) = s.position.transpose();
    tr.velocities.row(k) = s.velocity.transpose();
    stepper.step(s);
    tr.accelerations.row(k) = s.acceleration.transpose();
  }
  return tr;
}

}  // namespace tactus::dmp
