#pragma once
// First and second time derivatives of a sampled signal on any grid of strictly increasing times
// (uniform or not), as the DMP fit needs them from position-only demonstrations.
#include <Eigen/Core>

namespace tactus::dmp {

// For every sample, the derivatives of the parabola through it and its two neighbours (three-point
// Lagrange formulas; at the ends the parabola through the first or last three samples). Second
// order accurate in the step, exact for quadratics. With exactly two samples the velocity is the
// slope and the acceleration is 0. No smoothing: filter noisy recordings beforehand if needed.
// times_s: n strictly increasing times; values: n x d. Writes n x d velocities and accelerations.
// Preconditions (checked by Demonstration): n >= 2, times strictly increasing.
void differentiate(const Eigen::VectorXd& times_s, const Eigen::MatrixXd& values,
                   Eigen::MatrixXd& velocities, Eigen::MatrixXd& accelerations);

}  // namespace tactus::dmp
