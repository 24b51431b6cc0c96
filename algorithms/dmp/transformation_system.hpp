#pragma once
// The spring-damper transformation system of section 3.1, one per dimension:
//   dx2/dt = tau alpha_x (beta_x (g - x1) - x2) + tau a f,   dx1/dt = tau x2.
// Tactus keeps the real velocity v = dx1/dt = tau x2 in its states (so a change of tau between
// steps keeps the velocity continuous), which gives the single-variable form of section 3.1:
//   d2x1/dt2 = tau^2 alpha_x beta_x (g - x1) - tau alpha_x v + tau^2 a f.
#include <Eigen/Core>

namespace tactus::dmp {

struct DmpGains {
  double alpha_x = 25.0;
  double beta_x = 6.25;  // alpha_x / 4: critically damped
};

// The largest step the rollouts accept: tau * dt * alpha_x <= 1 keeps the semi-implicit Euler
// step well inside its stability region (about 25 steps per time constant of the damper).
[[nodiscard]] inline double max_stable_step_s(const DmpGains& gains, double tau) {
  return 1.0 / (tau * gains.alpha_x);
}

// Throws InputError unless tau > 0, dt > 0 and dt <= max_stable_step_s (the message gives the bound).
void check_step(const DmpGains& gains, double tau, double dt_s);

// Target forcing value of one demonstrated sample (section 3.1, rearranged dynamics):
//   f = (acc / tau^2 - alpha_x (beta_x (g - x) - v / tau)) / a.
[[nodiscard]] inline double target_forcing(const DmpGains& gains, double tau, double goal,
                                           double amplitude, double x, double v, double acc) {
  return (acc / (tau * tau) - gains.alpha_x * (gains.beta_x * (goal - x) - v / tau)) / amplitude;
}

// One semi-implicit Euler step of dt for every dimension at the given forcing values (which may
// include perceptual coupling): acceleration from the current state, then velocity, then position
// with the new velocity. Writes the acceleration it used. Real-time: allocates nothing.
inline void transformation_step(const DmpGains& gains, double tau, const Eigen::VectorXd& goal,
                                const Eigen::VectorXd& amplitude, const Eigen::VectorXd& forcing,
                                double dt_s, Eigen::VectorXd& position, Eigen::VectorXd& velocity,
                                Eigen::VectorXd& acceleration) {
  const double k = tau * tau * gains.alpha_x * gains.beta_x;
  const double c = tau * gains.alpha_x;
  const double t2 = tau * tau;
  for (Eigen::Index d = 0; d < position.size(); ++d) {
    const double acc = k * (goal[d] - position[d]) - c * velocity[d] + t2 * amplitude[d] * forcing[d];
    acceleration[d] = acc;
    velocity[d] += dt_s * acc;
    position[d] += dt_s * velocity[d];
  }
}

}  // namespace tactus::dmp
