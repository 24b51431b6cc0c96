#pragma once
// The ball calibration of thesis section 4.2.1: a small ball is pressed between the pads near one
// cell at a time at a known hand-plane position; the activated cell (largest reading) and the
// ball's position give, by linear regression, x = m1 col + b1 and y = m2 row + b2 for each pad.
#include <array>
#include <cstdint>
#include <functional>
#include <string>

#include "engine/scene/scene_spec.hpp"

namespace tactus::tasks {

struct PadCalibration {
  int presses = 0;         // presses that activated a cell of this pad
  double m1_m = 0.0;       // column spacing
  double b1_m = 0.0;       // x of column 0
  double m2_m = 0.0;       // row spacing
  double b2_m = 0.0;       // y of row 0
  double rms_x_m = 0.0;    // residuals of the two fits
  double rms_y_m = 0.0;
};

struct CalibrationOptions {
  int pad = -1;                  // 0, 1, or -1 for both
  double jitter_fraction = 0.2;  // ball placed within +-this fraction of a pitch of each cell centre
  double grip_force_n = 5.0;
};

// Runs the procedure in `scene` (normally "calibration", which holds the probe ball). `progress`
// is called after each press with (done, total).
std::array<PadCalibration, 2> calibrate_pads(const scene::SceneSpec& scene, const CalibrationOptions& options,
                                             std::uint64_t seed,
                                             const std::function<void(int, int)>& progress = {});

}  // namespace tactus::tasks
