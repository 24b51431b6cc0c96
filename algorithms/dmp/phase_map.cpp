#include "algorithms/dmp/phase_map.hpp"

#include <cmath>
#include <string>

#include "algorithms/common/error.hpp"

namespace tactus::dmp {

PhaseMap::PhaseMap(std::vector<int> phase_of_kernel, int phases)
    : phase_(std::move(phase_of_kernel)), phases_(phases) {
  if (phase_.empty()) throw InputError("phase map: no kernels");
  if (phases_ < 1) throw InputError("phase map: " + std::to_string(phases_) + " phases; need at least 1");
  for (std::size_t i = 0; i < phase_.size(); ++i) {
    if (phase_[i] != kNoPhase && (phase_[i] < 0 || phase_[i] >= phases_)) {
      throw InputError("phase map: kernel " + std::to_string(i) + " has phase " + std::to_string(phase_[i]) +
                       "; allowed: 0 .. " + std::to_string(phases_ - 1) + " or -1 (no feedback)");
    }
  }
}

PhaseMap PhaseMap::from_kernel_ranges(Eigen::Index kernels, const std::vector<KernelRange>& ranges) {
  if (kernels < 1) throw InputError("phase map: no kernels");
  if (ranges.empty()) throw InputError("phase map: no kernel ranges given");
  std::vector<int> phase(static_cast<std::size_t>(kernels), kNoPhase);
  for (std::size_t s = 0; s < ranges.size(); ++s) {
    const auto& r = ranges[s];
    if (r.first < 0 || r.last < r.first || r.last >= kernels) {
      throw InputError("phase map: range " + std::to_string(s) + " (" + std::to_string(r.first) + " .. " +
                       std::to_string(r.last) + ") must satisfy 0 <= first <= last <= " +
                       std::to_string(kernels - 1));
    }
    for (int i = r.first; i <= r.last; ++i) {
      if (phase[static_cast<std::size_t>(i)] != kNoPhase) {
        throw InputError("phase map: kernel " + std::to_string(i) + " is in ranges " +
                         std::to_string(phase[static_cast<std::size_t>(i)]) + " and " + std::to_string(s));
      }
      phase[static_cast<std::size_t>(i)] = static_cast<int>(s);
    }
  }
  return PhaseMap(std::move(phase), static_cast<int>(ranges.size()));
}

PhaseMap PhaseMap::from_labels(const Eigen::VectorXd& times_s, const std::vector<int>& labels,
                               const KernelBasis& basis, const CanonicalSystem& canonical) {
  const Eigen::Index n = times_s.size();
  if (static_cast<std::size_t>(n) != labels.size()) {
    throw InputError("phase labels: " + std::to_string(labels.size()) + " labels for " + std::to_string(n) +
                     " time stamps");
  }
  if (n < 2) throw InputError("phase labels: need at least 2 labelled samples");
  int phases = 0;
  for (Eigen::Index k = 0; k < n; ++k) {
    if (!std::isfinite(times_s[k]) || (k > 0 && !(times_s[k] > times_s[k - 1]))) {
      throw InputError("phase labels: time stamp " + std::to_string(k + 1) + " does not strictly increase");
    }
    const int l = labels[static_cast<std::size_t>(k)];
    if (l < 0) {
      throw InputError("phase labels: sample " + std::to_string(k + 1) + " has label " + std::to_string(l) +
                       "; labels are phase indices 0, 1, ...");
    }
    phases = l + 1 > phases ? l + 1 : phases;
  }
  const double t0 = times_s[0];
  const double duration = times_s[n - 1] - t0;
  std::vector<int> phase(static_cast<std::size_t>(basis.size()));
  for (Eigen::Index i = 0; i < basis.size(); ++i) {
    const double t = t0 + duration * canonical.time_of_phase(basis.centres()[i], 1.0);
    Eigen::Index nearest = 0;  // the earlier sample wins a tie
    for (Eigen::Index k = 1; k < n; ++k) {
      if (std::abs(times_s[k] - t) < std::abs(times_s[nearest] - t)) nearest = k;
    }
    phase[static_cast<std::size_t>(i)] = labels[static_cast<std::size_t>(nearest)];
  }
  return PhaseMap(std::move(phase), phases);
}

}  // namespace tactus::dmp
