#pragma once
// Tactile sensors described in files (assets/sensors/NAME.toml, docs/sensors.md): the taxel
// layout of one pad (a grid, or an explicit list of taxel centres), the foam, the read-out chain
// (the thesis's piezo-resistive law + divider + ADC, or a generic force-per-taxel read-out),
// per-taxel gain and offset, the scan and optional shear channels. A scene picks one for both pads
// ([tactile] sensor = "NAME" or a path) or per pad ([tactile.pad0] sensor = ...). The thesis's
// matrix, `thesis-8x8`, is the default: its file reproduces TactileSensorParams{} exactly.
#include <filesystem>
#include <string>
#include <vector>

#include "engine/sensors/tactile_params.hpp"

namespace tactus::scene {
class TomlTable;
}

namespace tactus::sensors {

struct SensorFile {
  std::string name;
  std::string description;
  std::string file;             // where it was read from ("" when made in code)
  TactileSensorParams params;   // the sensor's fields; both pads carry the file's layout
  [[nodiscard]] const PadGrid& pad() const { return params.pads[0]; }
};

// Throws InputError naming the file, line and field (unknown keys are errors).
SensorFile parse_sensor_file(const std::string& text, const std::string& file);
// The piezo-resistive read-out chain's keys of a table (divider, ADC, material law, threshold and
// saturation, noise), as a sensor file's [readout] and a scene's [tactile] both spell them; absent
// keys keep `e`'s values.
void read_piezo_chain(const scene::TomlTable& t, PiezoParams& e);
SensorFile load_sensor_file(const std::filesystem::path& path);
// NAME from assets/sensors, or a path to a .toml file.
SensorFile load_sensor(const std::string& name_or_path);
std::vector<std::string> sensor_names();

// The file text of a sensor (every field written; numbers in shortest round-trip form), so
// parse_sensor_file(format_sensor_file(s)) gives s back.
std::string format_sensor_file(const SensorFile& sensor);

// Puts the sensor on both pads of `params` (pads keep their offset_m; accelerometers and opening
// stay). `rate_hz` becomes the file's scan rate.
void apply_sensor(const SensorFile& sensor, TactileSensorParams& params);
// Puts the sensor's layout (and taxel gains/offsets) on one pad only. The other fields must equal
// those already in `params` (one read-out chain per gripper); InputError naming the first that differs.
void apply_sensor_to_pad(const SensorFile& sensor, int pad, TactileSensorParams& params);

}  // namespace tactus::sensors
