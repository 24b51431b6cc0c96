#pragma once
// The canonical system of section 3.1: dz/dt = -tau * alpha_z * z with z(0) = 1. Every DMP of a
// skill (the motion dimensions and the desired sensory trajectory) reads the same z, which is what
// keeps them in step whatever tau is.
#include <cmath>

namespace tactus::dmp {

struct CanonicalSystem {
  // ln(100): at t = 1/tau the phase has fallen to z = 0.01, so a DMP fitted with tau = 1/T (T the
  // demonstration's duration) has almost no forcing left at the demonstration's end.
  double alpha_z = 4.605170185988091;

  // z(t) = exp(-tau alpha_z t): the exact solution, used both for fitting and for stepping, so the
  // phase carries no integration error.
  [[nodiscard]] double phase_at(double t_s, double tau) const { return std::exp(-alpha_z * tau * t_s); }

  // Factor by which z shrinks over one step of dt seconds (exact).
  [[nodiscard]] double decay_per_step(double tau, double dt_s) const {
    return std::exp(-alpha_z * tau * dt_s);
  }

  // Time at which z reaches the given value (z in (0, 1]).
  [[nodiscard]] double time_of_phase(double z, double tau) const { return -std::log(z) / (alpha_z * tau); }
};

}  // namespace tactus::dmp
