#include "algorithms/dmp/kernel_basis.hpp"

#include <cmath>
#include <string>

#include "algorithms/common/error.hpp"

namespace tactus::dmp {

namespace {
constexpr double kHalfHeight = 4.0 * 0.69314718055994531;  // 4 ln 2
constexpr double kNegligibleExponent = 36.0;                 // exp(-36) ~ 2.3e-16
}  // namespace

KernelBasis KernelBasis::evenly_in_time(int kernels, const CanonicalSystem& canonical) {
  if (kernels < 1) {
    throw InputError("DMP kernels: " + std::to_string(kernels) + " is not allowed; use at least 1");
  }
  if (!(canonical.alpha_z > 0.0) || !std::isfinite(canonical.alpha_z)) {
    throw InputError("DMP alpha_z must be a positive finite number");
  }
  const Eigen::Index m = kernels;
  Eigen::VectorXd c(m), h(m);
  if (m == 1) {
    c[0] = 1.0;
    const double span = 1.0 - std::exp(-canonical.alpha_z);
    h[0] = kHalfHeight / (span * span);
  } else {
    for (Eigen::Index i = 0; i < m; ++i) {
      c[i] = std::exp(-canonical.alpha_z * static_cast<double>(i) / static_cast<double>(m - 1));
    }
    for (Eigen::Index i = 0; i + 1 < m; ++i) {
      const double d = c[i] - c[i + 1];
      h[i] = kHalfHeight / (d * d);
    }
    h[m - 1] = h[m - 2];
  }
  return KernelBasis(std::move(c), std::move(h));
}

KernelBasis::KernelBasis(Eigen::VectorXd centres, Eigen::VectorXd widths)
    : centres_(std::move(centres)), widths_(std::move(widths)) {
  if (centres_.size() < 1) throw InputError("DMP kernels: need at least one kernel centre");
  if (widths_.size() != centres_.size()) {
    throw InputError("DMP kernels: " + std::to_string(centres_.size()) + " centres but " +
                     std::to_string(widths_.size()) + " widths");
  }
  for (Eigen::Index i = 0; i < centres_.size(); ++i) {
    if (!(centres_[i] > 0.0 && centres_[i] <= 1.0)) {
      throw InputError("DMP kernels: centre " + std::to_string(i) + " must lie in (0, 1]");
    }
    if (!(widths_[i] > 0.0) || !std::isfinite(widths_[i])) {
      throw InputError("DMP kernels: width " + std::to_string(i) + " must be a positive finite number");
    }
  }
}

ActiveKernels KernelBasis::normalized_activations(double z, Eigen::Ref<Eigen::VectorXd> out) const {
  // Raw pointers: this runs every control step, and the indexed Eigen form costs twice the
  // instructions here.
  const Eigen::Index m = centres_.size();
  const double* c = centres_.data();
  const double* h = widths_.data();
  double* o = out.data();
  double a_min = INFINITY;
  for (Eigen::Index i = 0; i < m; ++i) {
    const double d = z - c[i];
    o[i] = h[i] * d * d;
    a_min = o[i] < a_min ? o[i] : a_min;
  }
  double sum = 0.0;
  Eigen::Index first = m, last = -1;
  for (Eigen::Index i = 0; i < m; ++i) {
    const double e = o[i] - a_min;
    if (e > kNegligibleExponent) {
      o[i] = 0.0;
    } else {
      o[i] = std::exp(-e);
      sum += o[i];
      first = i < first ? i : first;
      last = i;
    }
  }
  const double scale = 1.0 / sum;  // sum >= 1: the nearest kernel contributes exp(0)
  for (Eigen::Index i = first; i <= last; ++i) o[i] *= scale;
  return {first, last - first + 1};
}

}  // namespace tactus::dmp
