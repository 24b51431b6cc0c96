#include "engine/sensors/tactile_params.hpp"

#include <cmath>
#include <string>

#include "algorithms/common/error.hpp"
#include "engine/io/csv.hpp"

namespace tactus::sensors {

std::shared_ptr<const SensorLayout> make_layout(const TactileSensorParams& params, const Eigen::Vector2d& pad_shift_m) {
  auto layout = std::make_shared<SensorLayout>();
  for (int p = 0; p < 2; ++p) {
    const PadGrid& g = params.pads[p];
    const Eigen::Vector2d center = (p == 0 ? -0.5 : 0.5) * pad_shift_m + g.offset_m;
    if (!g.explicit_centers()) {
      layout->pads.push_back(PadLayout::grid(g.rows, g.cols, g.pitch_x_m, g.pitch_y_m, center.x(), center.y()));
      continue;
    }
    PadLayout pad;
    pad.rows = 1;
    pad.cols = static_cast<int>(g.centers_m.size());
    pad.cell_centers_m.resize(2, pad.cols);
    for (int k = 0; k < pad.cols; ++k) pad.cell_centers_m.col(k) = center + g.centers_m[static_cast<std::size_t>(k)];
    layout->pads.push_back(std::move(pad));
  }
  return layout;
}

namespace {
void check(bool ok, const std::string& field, double value, const std::string& allowed) {
  if (!ok) {
    throw InputError("tactile sensor: " + field + " = " + io::format_number(value) + " is out of range; allowed: " + allowed);
  }
}
}  // namespace

void validate(const TactileSensorParams& p) {
  for (int i = 0; i < 2; ++i) {
    const std::string pad = "pads[" + std::to_string(i) + "].";
    const PadGrid& g = p.pads[i];
    check(g.rows >= 1 && g.rows <= 256, pad + "rows", g.rows, "1 .. 256");
    check(g.cols >= 1 && g.cols <= 256, pad + "cols", g.cols, "1 .. 256");
    check(g.pitch_x_m >= 0.0005 && g.pitch_x_m <= 0.1, pad + "pitch_x_m", g.pitch_x_m, "0.0005 .. 0.1");
    check(g.pitch_y_m >= 0.0005 && g.pitch_y_m <= 0.1, pad + "pitch_y_m", g.pitch_y_m, "0.0005 .. 0.1");
    check(g.centers_m.size() <= 65536, pad + "centers_m count", static_cast<double>(g.centers_m.size()), "0 .. 65536");
    const auto n = static_cast<std::size_t>(g.taxels());
    check(g.taxel_gain.empty() || g.taxel_gain.size() == n, pad + "taxel_gain count",
          static_cast<double>(g.taxel_gain.size()), "0 or one per taxel (" + std::to_string(n) + ")");
    check(g.taxel_offset_counts.empty() || g.taxel_offset_counts.size() == n, pad + "taxel_offset_counts count",
          static_cast<double>(g.taxel_offset_counts.size()), "0 or one per taxel (" + std::to_string(n) + ")");
    for (double v : g.taxel_gain) check(v > 0.0 && v <= 100.0, pad + "taxel_gain", v, "0 < gain <= 100");
    for (double v : g.taxel_offset_counts) check(std::abs(v) <= 1e6, pad + "taxel_offset_counts", v, "-1e6 .. 1e6");
    if (g.explicit_centers()) {
      check(p.electronics.crosstalk == 0.0, "electronics.crosstalk (with explicit taxel centres)", p.electronics.crosstalk,
            "0: a taxel list has no row/column wiring");
    }
  }
  check(p.samples_per_cell >= 1 && p.samples_per_cell <= 16, "samples_per_cell", p.samples_per_cell, "1 .. 16");
  check(p.spread_m >= 0.0 && p.spread_m <= 0.05, "spread_m", p.spread_m, "0 .. 0.05");
  check(p.border_cells >= 0 && p.border_cells <= 4, "border_cells", p.border_cells, "0 .. 4");
  const PiezoParams& e = p.electronics;
  check(e.vcc_v > 0 && e.vcc_v <= 50, "electronics.vcc_v", e.vcc_v, "0 < V <= 50");
  check(e.pulldown_ohm >= 1 && e.pulldown_ohm <= 1e8, "electronics.pulldown_ohm", e.pulldown_ohm, "1 .. 1e8");
  check(e.adc_bits >= 4 && e.adc_bits <= 24, "electronics.adc_bits", e.adc_bits, "4 .. 24");
  check(e.a > 0, "electronics.a", e.a, "> 0");
  check(e.b > 0 && e.b <= 10, "electronics.b", e.b, "0 < b <= 10");
  check(e.threshold_kpa >= 0 && e.threshold_kpa < e.saturation_kpa, "electronics.threshold_kpa", e.threshold_kpa,
        "0 .. saturation_kpa");
  check(e.saturation_kpa > 0 && e.saturation_kpa <= 1e5, "electronics.saturation_kpa", e.saturation_kpa, "0 .. 1e5");
  check(e.noise_counts >= 0 && e.noise_counts <= 100, "electronics.noise_counts", e.noise_counts, "0 .. 100");
  check(e.crosstalk >= 0 && e.crosstalk <= 1, "electronics.crosstalk", e.crosstalk, "0 .. 1");
  check(p.rate_hz > 0 && p.rate_hz <= 1000, "rate_hz", p.rate_hz, "0 < Hz <= 1000");
  check(p.accel_range_g == 2 || p.accel_range_g == 4 || p.accel_range_g == 8, "accel_range_g", p.accel_range_g, "2, 4 or 8");
  check(p.accel_bits >= 4 && p.accel_bits <= 16, "accel_bits", p.accel_bits, "4 .. 16");
  check(p.accel_noise_g >= 0 && p.accel_noise_g <= 1, "accel_noise_g", p.accel_noise_g, "0 .. 1");
  check(p.opening_range_m > 0 && p.opening_range_m <= 1, "opening_range_m", p.opening_range_m, "0 .. 1");
  check(p.opening_bits >= 4 && p.opening_bits <= 16, "opening_bits", p.opening_bits, "4 .. 16");
  const ForceReadoutParams& f = p.force;
  check(f.gain_counts_per_n > 0 && f.gain_counts_per_n <= 1e9, "force.gain_counts_per_n", f.gain_counts_per_n, "0 < gain <= 1e9");
  check(std::abs(f.offset_counts) <= 1e6, "force.offset_counts", f.offset_counts, "-1e6 .. 1e6");
  check(f.adc_bits >= 4 && f.adc_bits <= 24, "force.adc_bits", f.adc_bits, "4 .. 24");
  check(f.noise_counts >= 0 && f.noise_counts <= 1e4, "force.noise_counts", f.noise_counts, "0 .. 1e4");
  check(p.foam_stiffness_kpa_per_mm > 0 && p.foam_stiffness_kpa_per_mm <= 1e5, "foam_stiffness_kpa_per_mm",
        p.foam_stiffness_kpa_per_mm, "0 < k <= 1e5");
  check(p.foam_thickness_m > 0 && p.foam_thickness_m <= 0.05, "foam_thickness_m", p.foam_thickness_m, "0 < m <= 0.05");
}

}  // namespace tactus::sensors
