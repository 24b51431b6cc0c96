#include "algorithms/localization/patch_features.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace tactus::localization {

namespace {

Eigen::Vector2d cell_center(const PadLayout& pad, int row, int col) {
  return pad.cell_centers_m.col(row * pad.cols + col);
}

// Hand-plane displacement of one step along the columns (ex) and rows (ey) at a cell, measured
// from the neighbouring cell centres.
void local_steps(const PadLayout& pad, int row, int col, Eigen::Vector2d& ex, Eigen::Vector2d& ey) {
  const auto perp = [](const Eigen::Vector2d& v) { return Eigen::Vector2d(-v.y(), v.x()); };
  const bool have_x = pad.cols > 1, have_y = pad.rows > 1;
  if (have_x) {
    const int c0 = col + 1 < pad.cols ? col : col - 1;
    ex = cell_center(pad, row, c0 + 1) - cell_center(pad, row, c0);
  }
  if (have_y) {
    const int r0 = row + 1 < pad.rows ? row : row - 1;
    ey = cell_center(pad, r0 + 1, col) - cell_center(pad, r0, col);
  }
  if (!have_x && have_y) ex = -perp(ey);
  if (!have_y && have_x) ey = perp(ex);
}

}  // namespace

Appearance patch_around(const TactileImage& image, int pad, int row, int col) {
  const PadLayout& pl = image.layout->pads[pad];
  Appearance a;
  for (int dr = -1; dr <= 1; ++dr) {
    for (int dc = -1; dc <= 1; ++dc) {
      const int r = std::clamp(row + dr, 0, pl.rows - 1);
      const int c = std::clamp(col + dc, 0, pl.cols - 1);
      a[(dr + 1) * 3 + (dc + 1)] = image.at(pad, r, c);
    }
  }
  return a;
}

Eigen::Vector2d patch_gradient(const TactileImage& image, int pad, int row, int col,
                               const Appearance& p) {
  const PadLayout& pl = image.layout->pads[pad];
  if (pl.rows == 1 && pl.cols == 1) return Eigen::Vector2d::Zero();
  // Sobel: derivative per index step along the columns (gc) and the rows (gr).
  const double gc = ((p[2] + 2.0 * p[5] + p[8]) - (p[0] + 2.0 * p[3] + p[6])) / 8.0;
  const double gr = ((p[6] + 2.0 * p[7] + p[8]) - (p[0] + 2.0 * p[1] + p[2])) / 8.0;
  Eigen::Vector2d ex = Eigen::Vector2d::UnitX(), ey = Eigen::Vector2d::UnitY();
  local_steps(pl, row, col, ex, ey);
  // The directional derivatives along ex and ey are gc and gr: J^T g = (gc, gr) with J = [ex ey].
  Eigen::Matrix2d jt;
  jt << ex.x(), ex.y(), ey.x(), ey.y();
  return jt.partialPivLu().solve(Eigen::Vector2d(gc, gr));
}

std::vector<Observation> extract_observations(const TactileImage& image, const FeatureParams& params) {
  std::vector<Observation> out;
  const SensorLayout& layout = *image.layout;
  for (int p = 0; p < layout.pad_count(); ++p) {
    const PadLayout& pl = layout.pads[p];
    for (int r = 0; r < pl.rows; ++r) {
      for (int c = 0; c < pl.cols; ++c) {
        if (!(image.at(p, r, c) > params.threshold_kpa)) continue;
        Observation o;
        o.pad = p;
        o.row = r;
        o.col = c;
        o.position_m = cell_center(pl, r, c);
        o.appearance_kpa = patch_around(image, p, r, c);
        const Eigen::Vector2d g = patch_gradient(image, p, r, c, o.appearance_kpa);
        o.gradient_kpa_per_m = g.norm();
        o.theta = std::atan2(g.y(), g.x());  // atan2(0, 0) = 0: a flat patch gets angle 0
        out.push_back(o);
      }
    }
  }
  return out;
}

}  // namespace tactus::localization
