#pragma once
// The JSON form of a TactileFrame (also the per-frame record of recordings):
// {t, opening_m, accel_g: [[x,y,z],[x,y,z]], normal_force_n: [f0, f1],
//  pads: [{rows, cols, pressure_kpa: [[...]], adc: [[...]], cell_centers_cm: [[[x,y],...]]}, ...]}
// Sensors with shear channels add to each pad shear_n: [[[x,y],...]] (N per cell, hand-plane axes)
// and friction_force_n: [x, y] (the solver's friction force on the pad).
#include <nlohmann/json.hpp>

#include "engine/sensors/tactile_frame.hpp"

namespace tactus::io {

// `with_geometry` adds each pad's cell centres (constant over a recording).
nlohmann::ordered_json frame_to_json(const sensors::TactileFrame& frame, bool with_geometry = true);

}  // namespace tactus::io
