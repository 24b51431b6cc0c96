#include "engine/tasks/tactile_features.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "algorithms/common/error.hpp"

namespace tactus::tasks {

namespace {

constexpr double kThesisCellM = 0.020;
constexpr double kPaPerKpa = 1000.0;

}  // namespace

FeatureChannels feature_channels_from_name(const std::string& name, const std::string& where) {
  if (name == "pressure") return FeatureChannels::pressure;
  if (name == "shear") return FeatureChannels::shear;
  if (name == "both") return FeatureChannels::both;
  throw InputError(where + ": '" + name + "' is not a channel choice; allowed: pressure, shear, both");
}

const char* feature_channels_name(FeatureChannels channels) {
  switch (channels) {
    case FeatureChannels::pressure: return "pressure";
    case FeatureChannels::shear: return "shear";
    case FeatureChannels::both: return "both";
  }
  return "pressure";
}

std::vector<std::string> feature_channels_names() { return {"pressure", "shear", "both"}; }

double cell_area_m2(const PadLayout& pad) {
  const Eigen::Matrix2Xd& c = pad.cell_centers_m;
  if (pad.rows >= 2 && pad.cols >= 2) {
    // Neighbours along a row and along a column of the grid.
    const double px = (c.col(1) - c.col(0)).norm();
    const double py = (c.col(pad.cols) - c.col(0)).norm();
    if (px > 0.0 && py > 0.0) return px * py;
  }
  double closest = std::numeric_limits<double>::infinity();
  for (Eigen::Index a = 0; a < c.cols(); ++a) {
    for (Eigen::Index b = a + 1; b < c.cols(); ++b) closest = std::min(closest, (c.col(a) - c.col(b)).norm());
  }
  if (!std::isfinite(closest) || closest <= 0.0) closest = kThesisCellM;
  return closest * closest;
}

TactileSeries analysis_series(const io::TactileCsv& csv, FeatureChannels channels, const std::string& source) {
  if (channels == FeatureChannels::pressure) return csv.series;
  if (!csv.shear) {
    throw InputError(source + ": --channels " + feature_channels_name(channels) +
                     " needs shear columns (shear_x_p{pad}_r{row}_c{col}, shear_y_p{pad}_r{row}_c{col}: a sensor "
                     "with [shear] enabled, e.g. triaxial-4x4); this file has none");
  }
  const SensorLayout& in = *csv.series.layout;
  const int cells = in.total_cells();
  // Traction of every cell, kPa: shear force over the cell's area.
  Eigen::VectorXd kpa_per_n(cells);
  for (int p = 0; p < in.pad_count(); ++p) {
    const PadLayout& pad = in.pads[static_cast<std::size_t>(p)];
    kpa_per_n.segment(in.pad_offset(p), pad.cells()).setConstant(1.0 / (cell_area_m2(pad) * kPaPerKpa));
  }
  const bool with_pressure = channels == FeatureChannels::both;
  auto layout = std::make_shared<SensorLayout>();
  const int copies = with_pressure ? 3 : 2;
  for (int k = 0; k < copies; ++k) layout->pads.insert(layout->pads.end(), in.pads.begin(), in.pads.end());
  Eigen::MatrixXd frames(static_cast<Eigen::Index>(copies) * cells, csv.series.size());
  Eigen::Index row = 0;
  if (with_pressure) {
    frames.middleRows(row, cells) = csv.series.frames;
    row += cells;
  }
  frames.middleRows(row, cells) = kpa_per_n.asDiagonal() * csv.shear->x_n;
  frames.middleRows(row + cells, cells) = kpa_per_n.asDiagonal() * csv.shear->y_n;
  return TactileSeries(std::move(layout), csv.series.t_s, std::move(frames));
}

}  // namespace tactus::tasks
