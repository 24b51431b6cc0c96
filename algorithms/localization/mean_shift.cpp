#include "algorithms/localization/mean_shift.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace tactus::localization {

Se2 mean_shift(const Se2Kde& kde, const Se2& start, const MeanShiftParams& params) {
  Se2 x = start;
  const double tol2 = params.tolerance * params.tolerance;
  for (int it = 0; it < params.max_iterations; ++it) {
    const Se2 next = kde.mean_shift_step(x);
    const double moved2 = kde.distance2(next, x);
    x = next;
    if (moved2 < tol2) break;
  }
  return x;
}

std::vector<std::size_t> mean_shift_starts(const Se2Kde& kde, const MeanShiftParams& params) {
  std::vector<std::size_t> order(kde.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return kde.weight(a) > kde.weight(b); });
  const double spacing2 = params.start_spacing * params.start_spacing;
  std::vector<std::size_t> starts;
  for (std::size_t i : order) {
    if (params.max_starts > 0 && static_cast<int>(starts.size()) >= params.max_starts) break;
    const Se2 p = kde.particle(i);
    bool near_taken = false;
    for (std::size_t s : starts) {
      if (kde.distance2(kde.particle(s), p) < spacing2) {
        near_taken = true;
        break;
      }
    }
    if (!near_taken) starts.push_back(i);
  }
  return starts;
}

std::vector<PoseMode> find_modes(const Se2Kde& kde, const MeanShiftParams& params) {
  std::vector<PoseMode> ends;
  for (std::size_t s : mean_shift_starts(kde, params)) {
    const Se2 m = mean_shift(kde, kde.particle(s), params);
    ends.push_back({m, kde.density(m), 1});
  }
  // Strongest end points first, so each merged mode keeps its best representative.
  std::stable_sort(ends.begin(), ends.end(),
                   [](const PoseMode& a, const PoseMode& b) { return a.score > b.score; });
  const double merge2 = params.merge_distance * params.merge_distance;
  std::vector<PoseMode> modes;
  for (const auto& e : ends) {
    bool merged = false;
    for (auto& m : modes) {
      if (kde.distance2(m.pose, e.pose) < merge2) {
        ++m.support;
        merged = true;
        break;
      }
    }
    if (!merged) modes.push_back(e);
  }
  return modes;
}

}  // namespace tactus::localization
