#pragma once
// The generic force-per-taxel read-out of sensor files (readout.kind = "force"): counts =
// taxel_gain * (gain_counts_per_n * F + offset_counts) + taxel_offset + noise, rounded and clipped
// to the ADC; the reported pressure inverts the nominal line (what an uncalibrated firmware does),
// clipped at 0. F is the taxel's normal force, pressure times its area.
#include "algorithms/common/rng.hpp"
#include "engine/sensors/tactile_params.hpp"

namespace tactus::sensors {

class ForceReadout {
 public:
  explicit ForceReadout(const ForceReadoutParams& params) : p_(params), max_count_((1L << params.adc_bits) - 1) {}

  [[nodiscard]] double counts_from_force(double force_n) const { return p_.gain_counts_per_n * force_n + p_.offset_counts; }
  [[nodiscard]] double reported_pressure_kpa(int counts, double area_m2) const;
  [[nodiscard]] long max_count() const { return max_count_; }

  // One pad of `n` taxels of area `area_m2`; gain and offset pointers may be null (1 and 0).
  void read_pad(const double* pressure_kpa, int n, double area_m2, Rng& rng, int* adc_out, double* reported_kpa_out,
                const double* taxel_gain, const double* taxel_offset_counts) const;

 private:
  ForceReadoutParams p_;
  long max_count_;
};

}  // namespace tactus::sensors
