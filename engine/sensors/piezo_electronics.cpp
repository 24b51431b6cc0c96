#include "engine/sensors/piezo_electronics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tactus::sensors {

PiezoElectronics::PiezoElectronics(const PiezoParams& params)
    : p_(params), max_count_((1 << params.adc_bits) - 1) {
  saturation_count_ = static_cast<int>(std::lround(counts_from_conductance(1.0 / resistance_ohm(p_.saturation_kpa))));
}

double PiezoElectronics::resistance_ohm(double pressure_kpa) const {
  const double excess = pressure_kpa - p_.c_kpa;
  if (excess <= 0.0) return std::numeric_limits<double>::infinity();
  return std::pow(excess / p_.a, -1.0 / p_.b);
}

double PiezoElectronics::pressure_from_resistance_kpa(double r_ohm) const {
  if (!std::isfinite(r_ohm)) return p_.c_kpa;
  return p_.a * std::pow(r_ohm, -p_.b) + p_.c_kpa;
}

double PiezoElectronics::counts_from_conductance(double g) const {
  // V_out / Vcc = R_pd / (R + R_pd) = g R_pd / (1 + g R_pd)
  const double x = g * p_.pulldown_ohm;
  return max_count_ * x / (1.0 + x);
}

double PiezoElectronics::reported_pressure_kpa(int counts) const {
  if (counts <= 0) return 0.0;
  if (counts >= saturation_count_) return p_.saturation_kpa;
  const double ratio = std::min(static_cast<double>(counts), max_count_ - 0.5) / max_count_;
  const double r = p_.pulldown_ohm * (1.0 - ratio) / ratio;  // R = (Vcc - Vout) / (Vout / R_pd)
  const double kpa = pressure_from_resistance_kpa(r);
  if (kpa < p_.threshold_kpa) return 0.0;
  return std::min(kpa, p_.saturation_kpa);
}

void PiezoElectronics::read_pad(const double* pressure_kpa, int rows, int cols, Rng& rng, int* adc_out,
                                double* reported_kpa_out, Eigen::MatrixXd& g, const double* taxel_gain,
                                const double* taxel_offset_counts) const {
  // Conductance of every cell; the material saturates, so pressures beyond the range do not
  // lower the resistance further.
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      const double kpa = std::min(pressure_kpa[r * cols + c], p_.saturation_kpa);
      const double res = resistance_ohm(kpa);
      g(r, c) = std::isfinite(res) ? 1.0 / res : 0.0;
    }
  }
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      double total = g(r, c);
      if (p_.crosstalk > 0.0) {
        // Ghost paths (r,c') -> (r',c') -> (r',c): three cells in series.
        double ghost = 0;
        for (int c2 = 0; c2 < cols; ++c2) {
          if (c2 == c || g(r, c2) <= 0) continue;
          for (int r2 = 0; r2 < rows; ++r2) {
            if (r2 == r || g(r2, c2) <= 0 || g(r2, c) <= 0) continue;
            ghost += 1.0 / (1.0 / g(r, c2) + 1.0 / g(r2, c2) + 1.0 / g(r2, c));
          }
        }
        total += p_.crosstalk * ghost;
      }
      double counts = counts_from_conductance(total);
      if (taxel_gain != nullptr) counts *= taxel_gain[r * cols + c];
      if (taxel_offset_counts != nullptr) counts += taxel_offset_counts[r * cols + c];
      if (p_.noise_counts > 0) counts += p_.noise_counts * rng.normal();
      const int q = static_cast<int>(std::clamp(std::lround(counts), 0L, static_cast<long>(max_count_)));
      adc_out[r * cols + c] = q;
      reported_kpa_out[r * cols + c] = reported_pressure_kpa(q);
    }
  }
}

}  // namespace tactus::sensors
