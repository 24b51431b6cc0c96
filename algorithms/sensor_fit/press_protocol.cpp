#include "algorithms/sensor_fit/press_protocol.hpp"

#include <algorithm>
#include <cmath>

#include "algorithms/common/rng.hpp"

namespace tactus::sensor_fit {

std::vector<Press> synthesize_presses(const PressModel& model, const SensorParams& truth, const ProtocolOptions& o,
                                      std::uint64_t seed) {
  Rng rng(seed);
  const TaxelArray& t = model.taxels();
  const int n = t.taxels();
  const Eigen::Vector2d lo = t.centers_m.rowwise().minCoeff(), hi = t.centers_m.rowwise().maxCoeff();
  std::vector<Press> out;
  Eigen::VectorXd kpa;
  for (int i = 0; i < o.presses; ++i) {
    Press p;
    if (o.protocol == Protocol::kBall) {
      p.shape = IndenterShape::kBall;
      p.radius_m = 0.010;
      const Eigen::Vector2d jitter(rng.uniform(-0.2, 0.2) * t.size_m.x(), rng.uniform(-0.2, 0.2) * t.size_m.y());
      p.position_m = t.centers_m.col(i % n) + jitter;
    } else {
      const int kind = static_cast<int>(rng.below(5));
      p.shape = kind < 3 ? IndenterShape::kBall : IndenterShape::kFlat;
      p.radius_m = kind < 3 ? 0.005 * (kind + 1) : 0.005 * (kind - 2);
      p.position_m = Eigen::Vector2d(rng.uniform(lo.x(), hi.x()), rng.uniform(lo.y(), hi.y()));
    }
    p.force_n = std::round(1000.0 * rng.uniform(o.force_min_n, o.force_max_n)) / 1000.0;  // a 1 mN scale
    const double depth = model.depth_for_force(p, truth.stiffness_kpa_per_mm);
    if (o.measure_depth) p.depth_m = std::round(depth * 1e6) / 1e6;
    model.taxel_pressure(p, depth, truth.stiffness_kpa_per_mm, truth.spread_m, kpa);
    p.counts.resize(n);
    for (int k = 0; k < n; ++k) {
      const double raw = truth.gain[k] * model.base_counts(kpa[k], truth) + truth.offset_counts[k] + truth.noise_counts * rng.normal();
      p.counts[k] = std::clamp(std::round(raw), 0.0, model.constants().max_count());
    }
    out.push_back(std::move(p));
  }
  return out;
}

}  // namespace tactus::sensor_fit
