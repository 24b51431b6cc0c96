#include "engine/sensors/sensor_file.hpp"

#include <cmath>
#include <sstream>

#include "algorithms/common/error.hpp"
#include "engine/io/atomic_file.hpp"
#include "engine/io/csv.hpp"
#include "engine/scene/assets.hpp"
#include "engine/scene/toml_reader.hpp"

namespace tactus::sensors {

namespace {

using scene::TomlTable;

std::vector<double> per_taxel(const TomlTable& t, const char* key, int taxels, double lo, double hi) {
  if (!t.has(key)) return {};
  const Eigen::VectorXd v = t.numbers(key, taxels, lo, hi);
  return {v.data(), v.data() + v.size()};
}

void read_layout(const TomlTable& t, PadGrid& g) {
  t.allow_only({"rows", "cols", "pitch_mm", "count", "centers_x_mm", "centers_y_mm", "taxel_size_mm"});
  const bool list = t.has("count") || t.has("centers_x_mm") || t.has("centers_y_mm");
  if (list) {
    if (t.has("rows") || t.has("cols") || t.has("pitch_mm")) {
      t.fail_here("give either a grid (rows, cols, pitch_mm) or a taxel list (count, centers_x_mm, centers_y_mm, taxel_size_mm), not both");
    }
    const int n = static_cast<int>(t.integer_or("count", 0, 1, 65536));
    if (!t.has("count")) t.fail("count", "missing; a taxel list needs count = N and N centres in centers_x_mm, centers_y_mm");
    const Eigen::VectorXd x = t.numbers("centers_x_mm", n, -100.0, 100.0);
    const Eigen::VectorXd y = t.numbers("centers_y_mm", n, -100.0, 100.0);
    const Eigen::VectorXd size = t.numbers("taxel_size_mm", 2, 0.5, 100.0);
    g.centers_m.clear();
    for (int k = 0; k < n; ++k) g.centers_m.emplace_back(0.001 * x[k], 0.001 * y[k]);
    g.rows = 1;
    g.cols = n;
    g.pitch_x_m = 0.001 * size.x();
    g.pitch_y_m = 0.001 * size.y();
    return;
  }
  g.centers_m.clear();
  g.rows = static_cast<int>(t.integer_or("rows", g.rows, 1, 256));
  g.cols = static_cast<int>(t.integer_or("cols", g.cols, 1, 256));
  const Eigen::Vector2d pitch = t.vec2_or("pitch_mm", {1000.0 * g.pitch_x_m, 1000.0 * g.pitch_y_m}, 0.5, 100.0);
  g.pitch_x_m = 0.001 * pitch.x();
  g.pitch_y_m = 0.001 * pitch.y();
}

void read_foam(const TomlTable& t, TactileSensorParams& p) {
  t.allow_only({"thickness_mm", "stiffness_kpa_per_mm", "spread_mm", "samples_per_taxel", "border_taxels"});
  p.foam_thickness_m = 0.001 * t.number_or("thickness_mm", 1000.0 * p.foam_thickness_m, 0.1, 50.0);
  p.foam_stiffness_kpa_per_mm = t.number_or("stiffness_kpa_per_mm", p.foam_stiffness_kpa_per_mm, 1e-3, 1e5);
  p.spread_m = 0.001 * t.number_or("spread_mm", 1000.0 * p.spread_m, 0.0, 50.0);
  p.samples_per_cell = static_cast<int>(t.integer_or("samples_per_taxel", p.samples_per_cell, 1, 16));
  p.border_cells = static_cast<int>(t.integer_or("border_taxels", p.border_cells, 0, 4));
}

void read_readout(const TomlTable& t, TactileSensorParams& p) {
  const std::string kind = t.choice_or("kind", {"piezo", "force"}, "piezo");
  const int taxels = p.pads[0].taxels();
  auto& e = p.electronics;
  if (kind == "piezo") {
    t.allow_only({"kind", "vcc_v", "pulldown_ohm", "adc_bits", "law_a", "law_b", "law_c_kpa", "threshold_kpa",
                  "saturation_kpa", "noise_counts", "crosstalk", "taxel_gain", "taxel_offset_counts"});
    p.readout = ReadoutKind::kPiezo;
    read_piezo_chain(t, e);
  } else {
    t.allow_only({"kind", "gain_counts_per_n", "offset_counts", "adc_bits", "noise_counts", "crosstalk", "taxel_gain",
                  "taxel_offset_counts"});
    p.readout = ReadoutKind::kForce;
    auto& f = p.force;
    f.gain_counts_per_n = t.number_or("gain_counts_per_n", f.gain_counts_per_n, 1e-6, 1e9);
    f.offset_counts = t.number_or("offset_counts", f.offset_counts, -1e6, 1e6);
    f.adc_bits = static_cast<int>(t.integer_or("adc_bits", f.adc_bits, 4, 24));
    f.noise_counts = t.number_or("noise_counts", f.noise_counts, 0.0, 1e4);
  }
  e.crosstalk = t.number_or("crosstalk", e.crosstalk, 0.0, 1.0);
  if (e.crosstalk > 0.0 && p.pads[0].explicit_centers()) {
    t.fail("crosstalk", "must be 0 for a taxel list (crosstalk models the ghost paths of a row/column matrix)");
  }
  p.pads[0].taxel_gain = per_taxel(t, "taxel_gain", taxels, 1e-6, 100.0);
  p.pads[0].taxel_offset_counts = per_taxel(t, "taxel_offset_counts", taxels, -1e6, 1e6);
}

void read_scan(const TomlTable& t, TactileSensorParams& p) {
  t.allow_only({"rate_hz", "column_scan"});
  p.rate_hz = t.number_or("rate_hz", p.rate_hz, 1.0, 1000.0);
  p.column_scan = t.boolean_or("column_scan", p.column_scan);
}

std::string num(double v) { return io::format_number(v); }

std::string list(const std::vector<double>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + num(v[i]);
  return s + "]";
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

}  // namespace

void read_piezo_chain(const TomlTable& t, PiezoParams& e) {
  e.vcc_v = t.number_or("vcc_v", e.vcc_v, 0.1, 50.0);
  e.pulldown_ohm = t.number_or("pulldown_ohm", e.pulldown_ohm, 1.0, 1e8);
  e.adc_bits = static_cast<int>(t.integer_or("adc_bits", e.adc_bits, 4, 24));
  e.a = t.number_or("law_a", e.a, 1e-9, 1e12);
  e.b = t.number_or("law_b", e.b, 1e-3, 10.0);
  e.c_kpa = t.number_or("law_c_kpa", e.c_kpa, -1000.0, 1000.0);
  e.threshold_kpa = t.number_or("threshold_kpa", e.threshold_kpa, 0.0, 1000.0);
  e.saturation_kpa = t.number_or("saturation_kpa", e.saturation_kpa, 0.1, 1e5);
  if (e.threshold_kpa >= e.saturation_kpa) t.fail("threshold_kpa", "must be below saturation_kpa");
  e.noise_counts = t.number_or("noise_counts", e.noise_counts, 0.0, 100.0);
}

SensorFile parse_sensor_file(const std::string& text, const std::string& file) {
  scene::TomlDocument doc(text, file);
  const TomlTable root = doc.root();
  root.allow_only({"name", "description", "layout", "foam", "readout", "scan", "shear"});
  SensorFile s;
  s.file = file;
  s.name = root.string_or("name", std::filesystem::path(file).stem().string());
  s.description = root.string_or("description", "");
  TactileSensorParams& p = s.params;
  p.sensor_name = s.name;
  PadGrid g;
  if (auto t = root.table("layout")) read_layout(*t, g);
  p.pads = {g, g};
  if (auto t = root.table("foam")) read_foam(*t, p);
  if (auto t = root.table("readout")) read_readout(*t, p);
  p.pads[1] = p.pads[0];
  if (auto t = root.table("scan")) read_scan(*t, p);
  if (auto t = root.table("shear")) {
    t->allow_only({"enabled"});
    p.shear = t->boolean_or("enabled", p.shear);
  }
  try {
    validate(p);
  } catch (const InputError& e) {
    throw InputError(file + ": " + e.what());
  }
  return s;
}

SensorFile load_sensor_file(const std::filesystem::path& path) { return parse_sensor_file(io::read_file(path), path.string()); }

SensorFile load_sensor(const std::string& name_or_path) {
  return load_sensor_file(scene::resolve_asset("sensors", name_or_path, "sensor"));
}

std::vector<std::string> sensor_names() { return scene::asset_names("sensors"); }

std::string format_sensor_file(const SensorFile& sensor) {
  const TactileSensorParams& p = sensor.params;
  const PadGrid& g = sensor.pad();
  std::ostringstream o;
  o << "name = " << quoted(sensor.name) << "\n";
  if (!sensor.description.empty()) o << "description = " << quoted(sensor.description) << "\n";
  o << "\n[layout]\n";
  if (g.explicit_centers()) {
    std::vector<double> x, y;
    for (const auto& c : g.centers_m) {
      x.push_back(1000.0 * c.x());
      y.push_back(1000.0 * c.y());
    }
    o << "count = " << g.centers_m.size() << "\ncenters_x_mm = " << list(x) << "\ncenters_y_mm = " << list(y)
      << "\ntaxel_size_mm = [" << num(1000.0 * g.pitch_x_m) << ", " << num(1000.0 * g.pitch_y_m) << "]\n";
  } else {
    o << "rows = " << g.rows << "\ncols = " << g.cols << "\npitch_mm = [" << num(1000.0 * g.pitch_x_m) << ", "
      << num(1000.0 * g.pitch_y_m) << "]\n";
  }
  o << "\n[foam]\nthickness_mm = " << num(1000.0 * p.foam_thickness_m)
    << "\nstiffness_kpa_per_mm = " << num(p.foam_stiffness_kpa_per_mm) << "\nspread_mm = " << num(1000.0 * p.spread_m)
    << "\nsamples_per_taxel = " << p.samples_per_cell << "\nborder_taxels = " << p.border_cells << "\n";
  o << "\n[readout]\n";
  const auto& e = p.electronics;
  if (p.readout == ReadoutKind::kPiezo) {
    o << "kind = \"piezo\"\nvcc_v = " << num(e.vcc_v) << "\npulldown_ohm = " << num(e.pulldown_ohm)
      << "\nadc_bits = " << e.adc_bits << "\nlaw_a = " << num(e.a) << "\nlaw_b = " << num(e.b)
      << "\nlaw_c_kpa = " << num(e.c_kpa) << "\nthreshold_kpa = " << num(e.threshold_kpa)
      << "\nsaturation_kpa = " << num(e.saturation_kpa) << "\nnoise_counts = " << num(e.noise_counts) << "\n";
  } else {
    const auto& f = p.force;
    o << "kind = \"force\"\ngain_counts_per_n = " << num(f.gain_counts_per_n) << "\noffset_counts = "
      << num(f.offset_counts) << "\nadc_bits = " << f.adc_bits << "\nnoise_counts = " << num(f.noise_counts) << "\n";
  }
  o << "crosstalk = " << num(e.crosstalk) << "\n";
  if (!g.taxel_gain.empty()) o << "taxel_gain = " << list(g.taxel_gain) << "\n";
  if (!g.taxel_offset_counts.empty()) o << "taxel_offset_counts = " << list(g.taxel_offset_counts) << "\n";
  o << "\n[scan]\nrate_hz = " << num(p.rate_hz) << "\ncolumn_scan = " << (p.column_scan ? "true" : "false") << "\n";
  o << "\n[shear]\nenabled = " << (p.shear ? "true" : "false") << "\n";
  return o.str();
}

namespace {

void copy_sensor_fields(const TactileSensorParams& from, TactileSensorParams& to) {
  to.samples_per_cell = from.samples_per_cell;
  to.spread_m = from.spread_m;
  to.border_cells = from.border_cells;
  to.electronics = from.electronics;
  to.column_scan = from.column_scan;
  to.rate_hz = from.rate_hz;
  to.sensor_name = from.sensor_name;
  to.readout = from.readout;
  to.force = from.force;
  to.foam_stiffness_kpa_per_mm = from.foam_stiffness_kpa_per_mm;
  to.foam_thickness_m = from.foam_thickness_m;
  to.shear = from.shear;
}

void put_pad(const PadGrid& from, PadGrid& to) {
  const Eigen::Vector2d offset = to.offset_m;
  to = from;
  to.offset_m = offset;
}

}  // namespace

void apply_sensor(const SensorFile& sensor, TactileSensorParams& params) {
  copy_sensor_fields(sensor.params, params);
  put_pad(sensor.pad(), params.pads[0]);
  put_pad(sensor.pad(), params.pads[1]);
}

void apply_sensor_to_pad(const SensorFile& sensor, int pad, TactileSensorParams& params) {
  TactileSensorParams mine = params;
  copy_sensor_fields(sensor.params, mine);
  // Compare the shared fields through their file form (everything but the layout).
  SensorFile a{"", "", "", mine}, b{"", "", "", params};
  a.params.pads = b.params.pads = {PadGrid{}, PadGrid{}};
  a.params.sensor_name = b.params.sensor_name;
  a.params.rate_hz = b.params.rate_hz;
  if (format_sensor_file(a) != format_sensor_file(b)) {
    throw InputError("sensor '" + sensor.name + "' for pad " + std::to_string(pad) +
                     ": its foam, read-out or shear settings differ from the gripper's sensor '" + params.sensor_name +
                     "'; pads may differ in layout only (set [tactile] sensor = \"" + sensor.name + "\" for both pads)");
  }
  put_pad(sensor.pad(), params.pads[static_cast<std::size_t>(pad)]);
}

}  // namespace tactus::sensors
