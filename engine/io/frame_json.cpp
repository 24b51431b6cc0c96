#include "engine/io/frame_json.hpp"

namespace tactus::io {

nlohmann::ordered_json frame_to_json(const sensors::TactileFrame& f, bool with_geometry) {
  using J = nlohmann::ordered_json;
  J out;
  out["t"] = f.t;
  out["opening_m"] = f.opening_m;
  out["accel_g"] = J::array();
  for (const auto& a : f.accel_g) out["accel_g"].push_back({a.x(), a.y(), a.z()});
  out["normal_force_n"] = {f.normal_force_n[0], f.normal_force_n[1]};
  out["pads"] = J::array();
  const auto& layout = *f.pressure.layout;
  for (int p = 0; p < layout.pad_count(); ++p) {
    const auto& pad = layout.pads[p];
    const int off = layout.pad_offset(p);
    J jp;
    jp["rows"] = pad.rows;
    jp["cols"] = pad.cols;
    J kpa = J::array(), adc = J::array(), centers = J::array();
    for (int r = 0; r < pad.rows; ++r) {
      J kr = J::array(), ar = J::array(), cr = J::array();
      for (int c = 0; c < pad.cols; ++c) {
        const int k = r * pad.cols + c;
        kr.push_back(f.pressure.pressure_kpa[off + k]);
        ar.push_back(f.adc.size() > 0 ? f.adc[off + k] : 0);
        cr.push_back({100.0 * pad.cell_centers_m(0, k), 100.0 * pad.cell_centers_m(1, k)});
      }
      kpa.push_back(kr);
      adc.push_back(ar);
      centers.push_back(cr);
    }
    jp["pressure_kpa"] = kpa;
    jp["adc"] = adc;
    if (f.shear_n.cols() == layout.total_cells()) {
      J shear = J::array();
      for (int r = 0; r < pad.rows; ++r) {
        J sr = J::array();
        for (int c = 0; c < pad.cols; ++c) {
          const int k = off + r * pad.cols + c;
          sr.push_back({f.shear_n(0, k), f.shear_n(1, k)});
        }
        shear.push_back(sr);
      }
      jp["shear_n"] = shear;
      jp["friction_force_n"] = {f.friction_force_n[p].x(), f.friction_force_n[p].y()};
    }
    if (with_geometry) jp["cell_centers_cm"] = centers;
    out["pads"].push_back(jp);
  }
  return out;
}

}  // namespace tactus::io
