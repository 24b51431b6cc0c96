#pragma once
// Which action phase each kernel belongs to (section 3.3.2): the feedback weights of all kernels
// of one phase are tied to a single learned weight theta_js.
#include <Eigen/Core>
#include <vector>

#include "algorithms/dmp/canonical_system.hpp"
#include "algorithms/dmp/kernel_basis.hpp"

namespace tactus::dmp {

class PhaseMap {
 public:
  static constexpr int kNoPhase = -1;  // a kernel outside every phase gets no feedback

  // phase_of_kernel[i] in 0 .. phases-1 or kNoPhase. Throws InputError on a bad entry.
  PhaseMap(std::vector<int> phase_of_kernel, int phases);

  // Inclusive 0-based kernel index ranges; range s is phase s. Ranges must lie inside
  // 0 .. kernels-1 and not overlap; kernels outside every range get kNoPhase.
  struct KernelRange {
    int first = 0;
    int last = 0;
  };
  static PhaseMap from_kernel_ranges(Eigen::Index kernels, const std::vector<KernelRange>& ranges);

  // Phase labels over the time stamps of the demonstration the DMP was fitted on (e.g. the spectral
  // clusters of its tactile frames, labels 0 .. S-1). Kernel i takes the label of the sample
  // nearest to the time its centre is reached, t0 + T (-ln c_i / alpha_z) with T the
  // demonstration's duration (the same time normalization as the fit). S = largest label + 1.
  static PhaseMap from_labels(const Eigen::VectorXd& times_s, const std::vector<int>& labels,
                              const KernelBasis& basis, const CanonicalSystem& canonical);

  [[nodiscard]] Eigen::Index kernels() const { return static_cast<Eigen::Index>(phase_.size()); }
  [[nodiscard]] int phases() const { return phases_; }
  [[nodiscard]] int phase_of(Eigen::Index kernel) const { return phase_[static_cast<std::size_t>(kernel)]; }
  [[nodiscard]] const std::vector<int>& phase_of_kernel() const { return phase_; }

  friend bool operator==(const PhaseMap&, const PhaseMap&) = default;

 private:
  std::vector<int> phase_;
  int phases_;
};

}  // namespace tactus::dmp
