#include "engine/io/layout_json.hpp"

#include <cmath>
#include <vector>

#include "algorithms/common/error.hpp"
#include "engine/io/json_fields.hpp"

namespace tactus::io {

namespace jf = json_fields;
using Json = nlohmann::ordered_json;


Json layout_to_json(const SensorLayout& layout, int cm_decimals) {
  const double scale = cm_decimals >= 0 ? std::pow(10.0, cm_decimals) : 0.0;
  const auto cm = [&](double m) { return scale > 0.0 ? std::round(m * 100.0 * scale) / scale : 100.0 * m; };
  Json pads = Json::array();
  for (const auto& p : layout.pads) {
    Json centers = Json::array();
    for (int i = 0; i < p.cells(); ++i) centers.push_back({cm(p.cell_centers_m(0, i)), cm(p.cell_centers_m(1, i))});
    pads.push_back({{"rows", p.rows}, {"cols", p.cols}, {"cell_centers_cm", centers}});
  }
  return {{"pads", pads}};
}

std::shared_ptr<const SensorLayout> layout_from_json(const Json& j, const std::string& where, bool strict) {
  if (strict) {
    jf::require_known_keys(j, {"pads"}, where);
  } else {
    jf::require_object(j, where);
  }
  const Json& pads = jf::member(j, "pads", where);
  if (!pads.is_array() || pads.empty()) throw InputError(where + ".pads: expected a non-empty list of pads");
  auto layout = std::make_shared<SensorLayout>();
  for (std::size_t p = 0; p < pads.size(); ++p) {
    const std::string at = where + ".pads[" + std::to_string(p) + "]";
    if (strict) jf::require_known_keys(pads[p], {"rows", "cols", "cell_centers_cm"}, at);
    PadLayout pad;
    pad.rows = static_cast<int>(jf::integer(jf::member(pads[p], "rows", at), 1, 1024, at + ".rows"));
    pad.cols = static_cast<int>(jf::integer(jf::member(pads[p], "cols", at), 1, 1024, at + ".cols"));
    const Eigen::MatrixXd c = jf::matrix(jf::member(pads[p], "cell_centers_cm", at), at + ".cell_centers_cm", pad.cells(), 2);
    pad.cell_centers_m = c.transpose() / 100.0;
    layout->pads.push_back(std::move(pad));
  }
  return layout;
}

namespace {
template <typename T>
Json image_json(const SensorLayout& layout, const T* values) {
  Json out = Json::array();
  for (int p = 0; p < layout.pad_count(); ++p) {
    const auto& pad = layout.pads[p];
    const T* v = values + layout.pad_offset(p);
    Json rows = Json::array();
    for (int r = 0; r < pad.rows; ++r) {
      Json row = Json::array();
      for (int c = 0; c < pad.cols; ++c) row.push_back(v[r * pad.cols + c]);
      rows.push_back(std::move(row));
    }
    out.push_back(std::move(rows));
  }
  return out;
}
}  // namespace

Json image_to_json(const SensorLayout& layout, const double* values) { return image_json(layout, values); }
Json image_to_json(const SensorLayout& layout, const int* values) { return image_json(layout, values); }

void image_from_json(const Json& j, const SensorLayout& layout, const std::string& where, Eigen::VectorXd& out) {
  if (!j.is_array() || static_cast<int>(j.size()) != layout.pad_count()) {
    throw InputError(where + ": expected one image per pad (" + std::to_string(layout.pad_count()) + ")");
  }
  out.resize(layout.total_cells());
  for (int p = 0; p < layout.pad_count(); ++p) {
    const auto& pad = layout.pads[p];
    const Eigen::MatrixXd m = jf::matrix(j[static_cast<std::size_t>(p)], where + "[" + std::to_string(p) + "]", pad.rows, pad.cols);
    for (int r = 0; r < pad.rows; ++r) {
      for (int c = 0; c < pad.cols; ++c) out[layout.pad_offset(p) + r * pad.cols + c] = m(r, c);
    }
  }
}

}  // namespace tactus::io
