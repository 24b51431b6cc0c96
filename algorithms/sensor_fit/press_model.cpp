#include "algorithms/sensor_fit/press_model.hpp"

#include <algorithm>
#include <cmath>

namespace tactus::sensor_fit {

PressModel::PressModel(TaxelArray taxels, ReadoutConstants constants) : taxels_(std::move(taxels)), c_(constants) {}

PressModel::Window PressModel::window(const Press& press, double spread_m) const {
  Window w;
  w.ds = std::min({0.001, press.radius_m / 5.0, taxels_.size_m.minCoeff() / 4.0});
  const double half = press.radius_m + 3.5 * spread_m + w.ds;
  const int k = static_cast<int>(std::ceil(half / w.ds));
  w.n = 2 * k + 1;
  w.origin = press.position_m - Eigen::Vector2d::Constant(k * w.ds);
  return w;
}

double PressModel::indentation(const Press& press, double depth_m, const Eigen::Vector2d& at) const {
  const double r2 = (at - press.position_m).squaredNorm();
  const double r = press.radius_m;
  if (r2 >= r * r) return 0.0;
  const double surface = press.shape == IndenterShape::kBall ? r - std::sqrt(r * r - r2) : 0.0;  // gap at depth 0
  return std::clamp(depth_m - surface, 0.0, c_.foam_thickness_m);
}

double PressModel::depth_for_force(const Press& press, double stiffness_kpa_per_mm) const {
  // F = k * sum(delta) * ds^2 over the indenter's footprint; monotone in depth, so bisection.
  const Window w = window(press, 0.0);
  const double k_pa_per_m = stiffness_kpa_per_mm * 1e6;
  auto force_at = [&](double d) {
    double sum = 0;
    for (int j = 0; j < w.n; ++j) {
      for (int i = 0; i < w.n; ++i) sum += indentation(press, d, w.origin + Eigen::Vector2d(i * w.ds, j * w.ds));
    }
    return k_pa_per_m * sum * w.ds * w.ds;
  };
  double lo = 0.0, hi = c_.foam_thickness_m + (press.shape == IndenterShape::kBall ? press.radius_m : 0.0);
  if (press.force_n <= 0.0) return 0.0;
  if (force_at(hi) <= press.force_n) return hi;
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi);
    (force_at(mid) < press.force_n ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

void PressModel::taxel_pressure(const Press& press, double depth_m, double stiffness_kpa_per_mm, double spread_m,
                                Eigen::VectorXd& out) const {
  out = Eigen::VectorXd::Zero(taxels_.taxels());
  if (depth_m <= 0.0) return;
  const Window w = window(press, spread_m);
  Eigen::MatrixXd field(w.n, w.n);  // (j, i): y, x
  for (int j = 0; j < w.n; ++j) {
    for (int i = 0; i < w.n; ++i) {
      field(j, i) = 1000.0 * stiffness_kpa_per_mm * indentation(press, depth_m, w.origin + Eigen::Vector2d(i * w.ds, j * w.ds));
    }
  }
  const double sigma = spread_m / w.ds;
  if (sigma > 1e-9) {
    const int radius = static_cast<int>(std::ceil(3.0 * sigma));
    std::vector<double> kernel(static_cast<std::size_t>(2 * radius + 1));
    double sum = 0;
    for (int t = -radius; t <= radius; ++t) sum += kernel[static_cast<std::size_t>(t + radius)] = std::exp(-0.5 * t * t / (sigma * sigma));
    for (auto& v : kernel) v /= sum;
    Eigen::MatrixXd tmp = Eigen::MatrixXd::Zero(w.n, w.n);
    for (int j = 0; j < w.n; ++j) {
      for (int i = 0; i < w.n; ++i) {
        const double v = field(j, i);
        if (v == 0.0) continue;
        for (int t = std::max(-radius, -i); t <= std::min(radius, w.n - 1 - i); ++t) tmp(j, i + t) += v * kernel[static_cast<std::size_t>(t + radius)];
      }
    }
    field.setZero();
    for (int j = 0; j < w.n; ++j) {
      for (int t = std::max(-radius, -j); t <= std::min(radius, w.n - 1 - j); ++t) {
        field.row(j + t) += kernel[static_cast<std::size_t>(t + radius)] * tmp.row(j);
      }
    }
  }
  const Eigen::Vector2d half = 0.5 * taxels_.size_m;
  const double cell_area = taxels_.size_m.prod();
  for (int k = 0; k < taxels_.taxels(); ++k) {
    const Eigen::Vector2d lo = (taxels_.centers_m.col(k) - half - w.origin) / w.ds;
    const Eigen::Vector2d hi = (taxels_.centers_m.col(k) + half - w.origin) / w.ds;
    // Half-open [lo, hi) in samples, so a sample on the border of two taxels counts once.
    const int i0 = std::max(0, static_cast<int>(std::ceil(lo.x() - 1e-9)));
    const int i1 = std::min(w.n - 1, static_cast<int>(std::ceil(hi.x() - 1e-9)) - 1);
    const int j0 = std::max(0, static_cast<int>(std::ceil(lo.y() - 1e-9)));
    const int j1 = std::min(w.n - 1, static_cast<int>(std::ceil(hi.y() - 1e-9)) - 1);
    if (i0 > i1 || j0 > j1) continue;
    out[k] = field.block(j0, i0, j1 - j0 + 1, i1 - i0 + 1).sum() * w.ds * w.ds / cell_area;
  }
}

double PressModel::base_counts(double pressure_kpa, const SensorParams& p) const {
  if (c_.chain == Chain::kForce) {
    return c_.force_gain_counts_per_n * 1000.0 * pressure_kpa * taxels_.size_m.prod() + c_.force_offset_counts;
  }
  const double excess = std::min(pressure_kpa, c_.saturation_kpa) - p.c_kpa;
  if (excess <= 0.0) return 0.0;
  const double r_ohm = std::pow(excess / p.a, -1.0 / p.b);
  const double x = c_.pulldown_ohm / r_ohm;
  return c_.max_count() * x / (1.0 + x);
}

double PressModel::counts(double pressure_kpa, const SensorParams& p, int k) const {
  const double raw = p.gain[k] * base_counts(pressure_kpa, p) + p.offset_counts[k];
  return std::clamp(raw, 0.0, c_.max_count());
}

}  // namespace tactus::sensor_fit
