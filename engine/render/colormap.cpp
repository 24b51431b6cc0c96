#include "engine/render/colormap.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace tactus::render {

Eigen::Vector3f colormap(double value, double max_value) {
  // Viridis sampled at nine evenly spaced points.
  static const std::array<Eigen::Vector3f, 9> stops = {
      Eigen::Vector3f(0.267f, 0.005f, 0.329f), Eigen::Vector3f(0.278f, 0.175f, 0.483f),
      Eigen::Vector3f(0.230f, 0.322f, 0.546f), Eigen::Vector3f(0.173f, 0.449f, 0.558f),
      Eigen::Vector3f(0.128f, 0.567f, 0.551f), Eigen::Vector3f(0.153f, 0.680f, 0.504f),
      Eigen::Vector3f(0.369f, 0.789f, 0.383f), Eigen::Vector3f(0.678f, 0.864f, 0.190f),
      Eigen::Vector3f(0.993f, 0.906f, 0.144f)};
  double s = max_value > 0 && std::isfinite(value) ? value / max_value : 0.0;
  s = std::clamp(s, 0.0, 1.0) * (stops.size() - 1);
  const auto i = std::min(static_cast<std::size_t>(s), stops.size() - 2);
  const auto f = static_cast<float>(s - static_cast<double>(i));
  return (1.0f - f) * stops[i] + f * stops[i + 1];
}

}  // namespace tactus::render
