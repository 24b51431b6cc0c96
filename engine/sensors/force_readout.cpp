#include "engine/sensors/force_readout.hpp"

#include <algorithm>
#include <cmath>

namespace tactus::sensors {

double ForceReadout::reported_pressure_kpa(int counts, double area_m2) const {
  const double force_n = (counts - p_.offset_counts) / p_.gain_counts_per_n;
  return std::max(0.0, force_n / area_m2 / 1000.0);
}

void ForceReadout::read_pad(const double* pressure_kpa, int n, double area_m2, Rng& rng, int* adc_out,
                            double* reported_kpa_out, const double* taxel_gain, const double* taxel_offset_counts) const {
  for (int k = 0; k < n; ++k) {
    double counts = counts_from_force(1000.0 * pressure_kpa[k] * area_m2);
    if (taxel_gain != nullptr) counts *= taxel_gain[k];
    if (taxel_offset_counts != nullptr) counts += taxel_offset_counts[k];
    if (p_.noise_counts > 0) counts += p_.noise_counts * rng.normal();
    const int q = static_cast<int>(std::clamp(std::lround(counts), 0L, max_count_));
    adc_out[k] = q;
    reported_kpa_out[k] = reported_pressure_kpa(q, area_m2);
  }
}

}  // namespace tactus::sensors
