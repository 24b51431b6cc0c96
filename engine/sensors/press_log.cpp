#include "engine/sensors/press_log.hpp"

#include <cmath>
#include <sstream>

#include "algorithms/common/error.hpp"
#include "engine/io/atomic_file.hpp"
#include "engine/io/csv.hpp"

namespace tactus::sensors {

sensor_fit::PressModel press_model_for(const SensorFile& s) {
  const PadGrid& g = s.pad();
  sensor_fit::TaxelArray t;
  t.size_m = Eigen::Vector2d(g.pitch_x_m, g.pitch_y_m);
  if (g.explicit_centers()) {
    t.centers_m.resize(2, static_cast<Eigen::Index>(g.centers_m.size()));
    for (std::size_t k = 0; k < g.centers_m.size(); ++k) t.centers_m.col(static_cast<Eigen::Index>(k)) = g.centers_m[k];
  } else {
    t.centers_m = PadLayout::grid(g.rows, g.cols, g.pitch_x_m, g.pitch_y_m, 0.0, 0.0).cell_centers_m;
  }
  sensor_fit::ReadoutConstants c;
  const auto& p = s.params;
  c.chain = p.readout == ReadoutKind::kPiezo ? sensor_fit::Chain::kPiezo : sensor_fit::Chain::kForce;
  c.foam_thickness_m = p.foam_thickness_m;
  c.vcc_v = p.electronics.vcc_v;
  c.pulldown_ohm = p.electronics.pulldown_ohm;
  c.adc_bits = p.readout == ReadoutKind::kPiezo ? p.electronics.adc_bits : p.force.adc_bits;
  c.saturation_kpa = p.electronics.saturation_kpa;
  c.force_gain_counts_per_n = p.force.gain_counts_per_n;
  c.force_offset_counts = p.force.offset_counts;
  return sensor_fit::PressModel(t, c);
}

sensor_fit::SensorParams fit_params_for(const SensorFile& s) {
  const auto& p = s.params;
  const int n = s.pad().taxels();
  sensor_fit::SensorParams f;
  f.stiffness_kpa_per_mm = p.foam_stiffness_kpa_per_mm;
  f.spread_m = p.spread_m;
  f.a = p.electronics.a;
  f.b = p.electronics.b;
  f.c_kpa = p.electronics.c_kpa;
  f.noise_counts = p.readout == ReadoutKind::kPiezo ? p.electronics.noise_counts : p.force.noise_counts;
  const auto& g = s.pad().taxel_gain;
  const auto& o = s.pad().taxel_offset_counts;
  f.gain = g.empty() ? Eigen::VectorXd::Ones(n) : Eigen::Map<const Eigen::VectorXd>(g.data(), n).eval();
  f.offset_counts = o.empty() ? Eigen::VectorXd::Zero(n) : Eigen::Map<const Eigen::VectorXd>(o.data(), n).eval();
  return f;
}

SensorFile with_fit(const SensorFile& base, const sensor_fit::SensorParams& f) {
  SensorFile s = base;
  auto& p = s.params;
  p.foam_stiffness_kpa_per_mm = f.stiffness_kpa_per_mm;
  p.spread_m = f.spread_m;
  if (p.readout == ReadoutKind::kPiezo) {
    p.electronics.a = f.a;
    p.electronics.b = f.b;
    p.electronics.c_kpa = f.c_kpa;
    p.electronics.noise_counts = std::min(f.noise_counts, 100.0);
  } else {
    p.force.noise_counts = std::min(f.noise_counts, 1e4);
  }
  for (auto& pad : p.pads) {
    pad.taxel_gain.assign(f.gain.data(), f.gain.data() + f.gain.size());
    pad.taxel_offset_counts.assign(f.offset_counts.data(), f.offset_counts.data() + f.offset_counts.size());
  }
  return s;
}

namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) {
    const auto b = field.find_first_not_of(" \t\r"), e = field.find_last_not_of(" \t\r");
    out.push_back(b == std::string::npos ? "" : field.substr(b, e - b + 1));
  }
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

const std::vector<std::string> kFixedColumns = {"press", "indenter", "radius_mm", "x_mm", "y_mm", "depth_mm", "force_n"};

}  // namespace

std::vector<sensor_fit::Press> parse_press_log(const std::string& text, const std::string& source, int taxels,
                                               int max_count) {
  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  bool have_header = false;
  std::vector<sensor_fit::Press> out;
  auto fail = [&](const std::string& what) -> void { throw InputError(source + ":" + std::to_string(line_no) + ": " + what); };
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    const auto fields = split(line);
    if (!have_header) {
      for (std::size_t i = 0; i < kFixedColumns.size(); ++i) {
        if (i >= fields.size() || fields[i] != kFixedColumns[i]) {
          fail("header column " + std::to_string(i + 1) + " is '" + (i < fields.size() ? fields[i] : std::string()) +
               "', expected '" + kFixedColumns[i] + "' (header: press,indenter,radius_mm,x_mm,y_mm,depth_mm,force_n,c0..c" +
               std::to_string(taxels - 1) + ")");
        }
      }
      const int counts = static_cast<int>(fields.size() - kFixedColumns.size());
      if (counts != taxels) {
        fail("the header has " + std::to_string(counts) + " count columns, the sensor has " + std::to_string(taxels) +
             " taxels (c0..c" + std::to_string(taxels - 1) + ")");
      }
      for (int k = 0; k < taxels; ++k) {
        if (fields[kFixedColumns.size() + static_cast<std::size_t>(k)] != "c" + std::to_string(k)) {
          fail("count column " + std::to_string(k + 1) + " is '" + fields[kFixedColumns.size() + static_cast<std::size_t>(k)] +
               "', expected 'c" + std::to_string(k) + "'");
        }
      }
      have_header = true;
      continue;
    }
    if (fields.size() != kFixedColumns.size() + static_cast<std::size_t>(taxels)) {
      fail(std::to_string(fields.size()) + " fields, the header has " + std::to_string(kFixedColumns.size() + taxels));
    }
    auto number = [&](std::size_t i, double lo, double hi) {
      const std::string name = i < kFixedColumns.size() ? kFixedColumns[i] : "c" + std::to_string(i - kFixedColumns.size());
      double v = 0;
      std::size_t used = 0;
      try {
        v = std::stod(fields[i], &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used == 0 || used != fields[i].size() || !std::isfinite(v)) fail("column '" + name + "': '" + fields[i] + "' is not a number");
      if (v < lo || v > hi) {
        fail("column '" + name + "': " + fields[i] + " is out of range; allowed: " + io::format_number(lo) + " .. " + io::format_number(hi));
      }
      return v;
    };
    sensor_fit::Press p;
    if (fields[1] == "ball") p.shape = sensor_fit::IndenterShape::kBall;
    else if (fields[1] == "flat") p.shape = sensor_fit::IndenterShape::kFlat;
    else fail("column 'indenter': '" + fields[1] + "' is not an indenter; allowed: ball, flat");
    p.radius_m = 0.001 * number(2, 0.1, 200.0);
    p.position_m = 0.001 * Eigen::Vector2d(number(3, -500.0, 500.0), number(4, -500.0, 500.0));
    p.depth_m = fields[5].empty() ? -1.0 : 0.001 * number(5, 0.0, 100.0);
    p.force_n = number(6, 0.0, 1e4);
    p.counts.resize(taxels);
    for (int k = 0; k < taxels; ++k) {
      const double c = number(kFixedColumns.size() + static_cast<std::size_t>(k), 0.0, max_count);
      if (c != std::floor(c)) fail("column 'c" + std::to_string(k) + "': " + fields[kFixedColumns.size() + static_cast<std::size_t>(k)] + " is not a whole count");
      p.counts[k] = c;
    }
    out.push_back(std::move(p));
  }
  if (!have_header) throw InputError(source + ": no header line (press,indenter,radius_mm,x_mm,y_mm,depth_mm,force_n,c0,...)");
  if (out.empty()) throw InputError(source + ": no presses after the header");
  return out;
}

std::vector<sensor_fit::Press> read_press_log(const std::filesystem::path& path, int taxels, int max_count) {
  return parse_press_log(io::read_file(path), path.string(), taxels, max_count);
}

std::string format_press_log(const std::vector<sensor_fit::Press>& presses, const std::string& comment) {
  std::ostringstream o;
  std::istringstream c(comment);
  std::string line;
  while (std::getline(c, line)) o << "# " << line << "\n";
  const int n = presses.empty() ? 0 : static_cast<int>(presses.front().counts.size());
  o << "press,indenter,radius_mm,x_mm,y_mm,depth_mm,force_n";
  for (int k = 0; k < n; ++k) o << ",c" << k;
  o << "\n";
  for (std::size_t i = 0; i < presses.size(); ++i) {
    const auto& p = presses[i];
    o << i << "," << (p.shape == sensor_fit::IndenterShape::kBall ? "ball" : "flat") << "," << io::format_number(1000.0 * p.radius_m)
      << "," << io::format_number(1000.0 * p.position_m.x()) << "," << io::format_number(1000.0 * p.position_m.y()) << ","
      << (p.depth_m >= 0.0 ? io::format_number(1000.0 * p.depth_m) : std::string()) << "," << io::format_number(p.force_n);
    for (int k = 0; k < n; ++k) o << "," << static_cast<long long>(p.counts[k]);
    o << "\n";
  }
  return o.str();
}

}  // namespace tactus::sensors
