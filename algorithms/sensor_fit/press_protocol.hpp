#pragma once
// Synthetic press sets for `sensor synth-log` (docs/sensors.md). Both are seeded:
//   - kBall, the thesis-style ball presses (section 4.2.1): a 2 cm ball (radius 10 mm) pressed
//     near one taxel after another (within +-20% of the taxel size of its centre), cycling over
//     the taxels, with forces uniform in [force_min_n, force_max_n];
//   - kMixed: balls of radius 5, 10 or 15 mm and flat punches of radius 5 or 10 mm anywhere over
//     the array, same forces.
// Counts are the model's plus Gaussian noise (SensorParams::noise_counts), rounded and clipped
// to the ADC; the depth is the model's, rounded to 1 micrometre (a measured indenter position).
#include <cstdint>
#include <vector>

#include "algorithms/sensor_fit/press_model.hpp"

namespace tactus::sensor_fit {

enum class Protocol { kBall, kMixed };

struct ProtocolOptions {
  Protocol protocol = Protocol::kBall;
  int presses = 128;
  double force_min_n = 2.0;
  double force_max_n = 20.0;
  bool measure_depth = true;
};

std::vector<Press> synthesize_presses(const PressModel& model, const SensorParams& truth, const ProtocolOptions& options,
                                      std::uint64_t seed);

}  // namespace tactus::sensor_fit
