#include "algorithms/dmp/finite_difference.hpp"

namespace tactus::dmp {

namespace {

// Weights that turn y0, y1, y2 into the first and second derivative, at time `at`, of the
// parabola through (t0, y0), (t1, y1), (t2, y2): derivatives of the Lagrange basis polynomials.
struct ParabolaWeights {
  double d1[3];  // first-derivative weights of y0, y1, y2
  double d2[3];  // second-derivative weights
};

ParabolaWeights parabola_weights(double t0, double t1, double t2, double at) {
  const double a = (t0 - t1) * (t0 - t2);
  const double b = (t1 - t0) * (t1 - t2);
  const double c = (t2 - t0) * (t2 - t1);
  ParabolaWeights w{};
  w.d1[0] = ((at - t1) + (at - t2)) / a;
  w.d1[1] = ((at - t0) + (at - t2)) / b;
  w.d1[2] = ((at - t0) + (at - t1)) / c;
  w.d2[0] = 2.0 / a;
  w.d2[1] = 2.0 / b;
  w.d2[2] = 2.0 / c;
  return w;
}

}  // namespace

void differentiate(const Eigen::VectorXd& times_s, const Eigen::MatrixXd& values,
                   Eigen::MatrixXd& velocities, Eigen::MatrixXd& accelerations) {
  const Eigen::Index n = values.rows();
  velocities.setZero(n, values.cols());
  accelerations.setZero(n, values.cols());
  if (n < 2) return;
  if (n == 2) {
    const auto slope = ((values.row(1) - values.row(0)) / (times_s[1] - times_s[0])).eval();
    velocities.row(0) = slope;
    velocities.row(1) = slope;
    return;
  }
  for (Eigen::Index k = 0; k < n; ++k) {
    const Eigen::Index mid = k == 0 ? 1 : (k == n - 1 ? n - 2 : k);
    const auto w = parabola_weights(times_s[mid - 1], times_s[mid], times_s[mid + 1], times_s[k]);
    velocities.row(k) = w.d1[0] * values.row(mid - 1) + w.d1[1] * values.row(mid) +
                        w.d1[2] * values.row(mid + 1);
    accelerations.row(k) = w.d2[0] * values.row(mid - 1) + w.d2[1] * values.row(mid) +
                           w.d2[2] * values.row(mid + 1);
  }
}

}  // namespace tactus::dmp
