#include "algorithms/localization/reachable_angles.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tactus::localization {

ReachableAngles::ReachableAngles(std::vector<double> angles_rad, double margin_rad, double fill_gap_rad)
    : angles_(std::move(angles_rad)), margin_(margin_rad), fill_gap_(fill_gap_rad) {
  if (!(margin_rad >= 0.0) || !std::isfinite(margin_rad)) {
    throw std::invalid_argument("reachable angles: the margin must be a finite angle >= 0");
  }
  if (!(fill_gap_rad >= 0.0) || !std::isfinite(fill_gap_rad)) {
    throw std::invalid_argument("reachable angles: the filled gap must be a finite angle >= 0");
  }
  for (double& a : angles_) {
    if (!std::isfinite(a)) throw std::invalid_argument("reachable angles: an angle is not finite");
    a = wrap_angle(a);
  }
  std::sort(angles_.begin(), angles_.end());
  for (std::size_t i = 0; i < angles_.size(); ++i) {
    const double next = i + 1 < angles_.size() ? angles_[i + 1] : angles_.front() + 2.0 * kPi;
    const double gap = next - angles_[i];
    const bool closed = gap <= 2.0 * margin_ || (angles_.size() >= 2 && gap <= fill_gap_);
    if (!closed) restricts_ = true;
  }
}

ReachableAngles ReachableAngles::from_training(const std::vector<TrainingGrasp>& grasps,
                                               const AnglePriorParams& params) {
  if (!params.from_training) return {};
  std::vector<double> a;
  a.reserve(grasps.size());
  for (const auto& g : grasps) a.push_back(g.object_pose.theta);
  return {std::move(a), params.margin_rad, params.fill_gap_rad};
}

bool ReachableAngles::contains(double theta) const {
  if (!restricts_) return true;
  for (double a : angles_) {
    if (std::abs(angle_diff(theta, a)) <= margin_) return true;
  }
  if (angles_.size() < 2 || fill_gap_ <= 0.0) return false;
  // The gap theta lies in: between its sorted neighbours, across +-pi at the ends.
  const double t = wrap_angle(theta);
  const auto hi_it = std::upper_bound(angles_.begin(), angles_.end(), t);
  const double hi = hi_it == angles_.end() ? angles_.front() + 2.0 * kPi : *hi_it;
  const double lo = hi_it == angles_.begin() ? angles_.back() - 2.0 * kPi : *(hi_it - 1);
  return hi - lo <= fill_gap_;
}

std::vector<double> ReachableAngles::spread(int count) const {
  std::vector<double> out;
  if (count < 1) return out;
  if (!restricts()) {
    for (int k = 0; k < count; ++k) out.push_back(wrap_angle(2.0 * kPi * k / count));
    return out;
  }
  constexpr int kSteps = 3600;
  std::vector<double> grid;
  for (int s = 0; s < kSteps; ++s) {
    const double a = wrap_angle(-kPi + 2.0 * kPi * (s + 0.5) / kSteps);
    if (contains(a)) grid.push_back(a);
  }
  if (grid.empty()) return out;  // cannot happen: every training angle is within its own margin
  const int n = std::min<int>(count, static_cast<int>(grid.size()));
  for (int k = 0; k < n; ++k) {
    // Centres of n equal slices of the reachable steps.
    const auto i = static_cast<std::size_t>((2 * k + 1) * static_cast<long long>(grid.size()) / (2 * n));
    out.push_back(grid[i]);
  }
  return out;
}

void ReachableAngles::rank(std::vector<PoseMode>& modes) const {
  if (!restricts()) return;
  std::stable_partition(modes.begin(), modes.end(), [&](const PoseMode& m) { return contains(m.pose.theta); });
}

}  // namespace tactus::localization
