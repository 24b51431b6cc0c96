#pragma once
// Smooth demonstration signals with known derivatives for the DMP tests.
#include <Eigen/Core>
#include <cmath>
#include <numbers>

#include "algorithms/common/rng.hpp"
#include "algorithms/dmp/demonstration.hpp"

namespace tactus::test {

// Minimum-jerk transition from a to b over s in [0, 1], plus a bump b4 sin^4(pi s) that leaves the
// ends at rest: a movement with a via-point-like detour.
inline double reach(double s, double a, double b, double bump) {
  const double mj = 10 * std::pow(s, 3) - 15 * std::pow(s, 4) + 6 * std::pow(s, 5);
  return a + (b - a) * mj + bump * std::pow(std::sin(std::numbers::pi * s), 4);
}

// A 3-D reach-and-scrape-like movement over duration_s: x moves 0.3 m, y 0.1 m with a detour,
// z goes down 0.08 m and comes back near its start (a return movement).
inline Eigen::Vector3d movement(double s) {
  return {reach(s, 0.0, 0.3, 0.05), reach(s, 0.2, 0.1, -0.04),
          0.5 - 0.08 * std::pow(std::sin(std::numbers::pi * s), 2) + 0.002 * s};
}

// Samples `movement` at `times` (seconds from t0) for a demonstration lasting duration_s.
inline dmp::Demonstration sample_movement(const Eigen::VectorXd& times, double duration_s) {
  dmp::Demonstration d;
  d.name = "synthetic";
  d.times_s = times;
  d.positions.resize(times.size(), 3);
  for (Eigen::Index i = 0; i < times.size(); ++i) {
    d.positions.row(i) = movement((times[i] - times[0]) / duration_s).transpose();
  }
  return d;
}

inline Eigen::VectorXd uniform_times(double t0, double duration_s, double rate_hz) {
  const auto n = static_cast<Eigen::Index>(std::llround(duration_s * rate_hz)) + 1;
  Eigen::VectorXd t(n);
  for (Eigen::Index i = 0; i < n; ++i) t[i] = t0 + duration_s * static_cast<double>(i) / static_cast<double>(n - 1);
  return t;
}

// 50 Hz frame times with +-4 ms jitter, as a tactile recorder stamps them (first and last exact).
inline Eigen::VectorXd jittered_frame_times(double t0, double duration_s, std::uint64_t seed) {
  Eigen::VectorXd t = uniform_times(t0, duration_s, 50.0);
  Rng rng(seed);
  for (Eigen::Index i = 1; i + 1 < t.size(); ++i) t[i] += rng.uniform(-0.004, 0.004);
  return t;
}

// Linear interpolation of a sampled column at time t.
inline double interpolate(const Eigen::VectorXd& times, const Eigen::VectorXd& values, double t) {
  if (t <= times[0]) return values[0];
  for (Eigen::Index i = 1; i < times.size(); ++i) {
    if (t <= times[i]) {
      const double u = (t - times[i - 1]) / (times[i] - times[i - 1]);
      return values[i - 1] + u * (values[i] - values[i - 1]);
    }
  }
  return values[values.size() - 1];
}

}  // namespace tactus::test
