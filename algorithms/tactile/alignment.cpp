#include "algorithms/tactile/alignment.hpp"

#include <Eigen/LU>
#include <cmath>
#include <stdexcept>
#include <string>

namespace tactus {

namespace {

Eigen::Vector2d rotate_minus_90(const Eigen::Vector2d& v) { return {v.y(), -v.x()}; }
Eigen::Vector2d rotate_plus_90(const Eigen::Vector2d& v) { return {-v.y(), v.x()}; }

}  // namespace

ImageWarper::ImageWarper(std::shared_ptr<const SensorLayout> layout) : layout_(std::move(layout)) {
  if (!layout_) throw std::invalid_argument("image warper: no layout");
  for (int p = 0; p < layout_->pad_count(); ++p) {
    const PadLayout& pad = layout_->pads[static_cast<std::size_t>(p)];
    const std::string name = "image warper: pad " + std::to_string(p);
    if (pad.cell_centers_m.cols() != pad.cells()) {
      throw std::invalid_argument(name + " has " + std::to_string(pad.cell_centers_m.cols()) +
                                  " cell centres for " + std::to_string(pad.cells()) + " cells");
    }
    if (pad.cells() == 1) throw std::invalid_argument(name + " is a single cell; its size is unknown");
    const auto centre = [&](int r, int c) -> Eigen::Vector2d {
      return pad.cell_centers_m.col(r * pad.cols + c);
    };
    // Grid axes from neighbouring cells; a pad one cell wide takes the missing axis at right
    // angles to the other, with the same length (square cells).
    const Eigen::Vector2d origin = centre(0, 0);
    Eigen::Vector2d col_axis = Eigen::Vector2d::Zero(), row_axis = Eigen::Vector2d::Zero();
    if (pad.cols > 1) col_axis = centre(0, 1) - origin;
    if (pad.rows > 1) row_axis = centre(1, 0) - origin;
    if (pad.cols == 1) col_axis = rotate_minus_90(row_axis);
    if (pad.rows == 1) row_axis = rotate_plus_90(col_axis);
    Eigen::Matrix2d axes;
    axes << col_axis, row_axis;
    const double scale = std::max(col_axis.norm(), row_axis.norm());
    if (!(std::abs(axes.determinant()) > 1e-12 * scale * scale)) {
      throw std::invalid_argument(name + ": cell centres do not span the plane");
    }
    for (int r = 0; r < pad.rows; ++r) {
      for (int c = 0; c < pad.cols; ++c) {
        const Eigen::Vector2d predicted = origin + axes * Eigen::Vector2d(c, r);
        if ((predicted - centre(r, c)).norm() > 1e-6 * scale) {
          throw std::invalid_argument(name + ": cell centres are not a regular grid (cell r" +
                                      std::to_string(r) + " c" + std::to_string(c) +
                                      " is off the grid of its neighbours); alignment needs one");
        }
      }
    }
    grids_.push_back({origin, axes.inverse()});
  }
}

void ImageWarper::warp(const Eigen::Ref<const Eigen::VectorXd>& in, const Se2& motion,
                       Eigen::Ref<Eigen::VectorXd> out) const {
  const int cells = layout_->total_cells();
  if (in.size() != cells || out.size() != cells) {
    throw std::invalid_argument("image warper: images of " + std::to_string(in.size()) + " and " +
                                std::to_string(out.size()) + " cells for a layout of " +
                                std::to_string(cells));
  }
  // motion^-1 as a matrix once (not two trigonometric calls per cell).
  const Se2 inverse = motion.inverse();
  const Eigen::Matrix2d rotation = inverse.rotation();
  const Eigen::Vector2d translation = inverse.translation();
  int offset = 0;
  for (int p = 0; p < layout_->pad_count(); ++p) {
    const PadLayout& pad = layout_->pads[static_cast<std::size_t>(p)];
    const PadGrid& grid = grids_[static_cast<std::size_t>(p)];
    const double* src = in.data() + offset;
    // Value of this pad's cell (r, c), 0 off the pad.
    const auto value = [&](int r, int c) {
      return (r >= 0 && r < pad.rows && c >= 0 && c < pad.cols) ? src[r * pad.cols + c] : 0.0;
    };
    for (int k = 0; k < pad.cells(); ++k) {
      const Eigen::Vector2d source = rotation * pad.cell_centers_m.col(k) + translation;
      const Eigen::Vector2d g = grid.to_grid * (source - grid.origin_m);  // (column, row)
      double v = 0.0;
      // Beyond one cell outside the pad every neighbour is off the pad (also keeps the integer
      // conversion in range for far-away points).
      if (g.x() > -1.0 && g.x() < pad.cols && g.y() > -1.0 && g.y() < pad.rows) {
        // floor by truncation of a positive number (g > -1): no libm call on baseline x86-64.
        const int c = static_cast<int>(g.x() + 1.0) - 1, r = static_cast<int>(g.y() + 1.0) - 1;
        const double fc = g.x() - c, fr = g.y() - r;
        v = (1.0 - fr) * ((1.0 - fc) * value(r, c) + fc * value(r, c + 1)) +
            fr * ((1.0 - fc) * value(r + 1, c) + fc * value(r + 1, c + 1));
      }
      out[offset + k] = v;
    }
    offset += pad.cells();
  }
}

TactileImage ImageWarper::warp(const TactileImage& in, const Se2& motion) const {
  TactileImage out(layout_);
  warp(in.pressure_kpa, motion, out.pressure_kpa);
  return out;
}

Eigen::MatrixXd ImageWarper::warp_frames(const Eigen::MatrixXd& frames, const Se2& motion) const {
  Eigen::MatrixXd out(frames.rows(), frames.cols());
  for (Eigen::Index k = 0; k < frames.cols(); ++k) warp(frames.col(k), motion, out.col(k));
  return out;
}

Eigen::MatrixXd ImageWarper::warp_frames(const Eigen::MatrixXd& frames,
                                         const std::vector<Se2>& motions) const {
  if (static_cast<Eigen::Index>(motions.size()) != frames.cols()) {
    throw std::invalid_argument("image warper: " + std::to_string(motions.size()) +
                                " motions for " + std::to_string(frames.cols()) + " frames");
  }
  Eigen::MatrixXd out(frames.rows(), frames.cols());
  for (Eigen::Index k = 0; k < frames.cols(); ++k) {
    warp(frames.col(k), motions[static_cast<std::size_t>(k)], out.col(k));
  }
  return out;
}

Se2 alignment_motion(const Se2& estimated, const Se2& reference) {
  return reference * estimated.inverse();
}

}  // namespace tactus
