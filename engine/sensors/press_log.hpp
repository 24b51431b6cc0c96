#pragma once
// Press logs, the input of `sensor fit` and output of `sensor synth-log` (docs/sensors.md): a CSV
// with one press per line,
//
//   # comment lines start with '#'
//   press,indenter,radius_mm,x_mm,y_mm,depth_mm,force_n,c0,c1,...,c{N-1}
//   0,ball,10,-70.3,-69.1,2.713,5.021,0,0,412,...
//
// - press: any label (a number); indenter: "ball" (a sphere) or "flat" (a round flat punch);
//   radius_mm: its radius; x_mm, y_mm: its centre in the pad frame (the sensor layout's frame,
//   the array centred at 0); depth_mm: how far it reaches into the undeformed foam, or empty when
//   not measured; force_n: the measured normal force; c0..c{N-1}: the raw frame, whole ADC counts
//   of every taxel in layout order (row-major), N the sensor's taxel count.
// Errors are InputError "FILE:LINE: ..." naming the column. Also the bridge between sensor files
// and the fit's model (algorithms/sensor_fit).
#include <filesystem>
#include <string>
#include <vector>

#include "algorithms/sensor_fit/press_model.hpp"
#include "engine/sensors/sensor_file.hpp"

namespace tactus::sensors {

sensor_fit::PressModel press_model_for(const SensorFile& sensor);
sensor_fit::SensorParams fit_params_for(const SensorFile& sensor);  // gains 1 / offsets 0 where the file has none
// `base` with the fitted stiffness, spread, law, gains, offsets and noise put in.
SensorFile with_fit(const SensorFile& base, const sensor_fit::SensorParams& fitted);

std::vector<sensor_fit::Press> parse_press_log(const std::string& text, const std::string& source, int taxels,
                                               int max_count);
std::vector<sensor_fit::Press> read_press_log(const std::filesystem::path& path, int taxels, int max_count);
std::string format_press_log(const std::vector<sensor_fit::Press>& presses, const std::string& comment);

}  // namespace tactus::sensors
