#pragma once
// Alignment of tactile images: moving the pressure pattern by a rigid motion of the hand plane,
// so that grasps of an object at different in-hand poses can be compared cell by cell (PCA),
// by kernel similarity (phases) or over time (DTW).
//
// The warp works in hand-plane coordinates through the cell centres of the layout, so it is the
// same for both pads (which sit half a cell apart in the thesis's gripper) and any layout whose
// pads are regular grids: the output value at cell centre c is the pad's pressure field at
// motion^-1(c), interpolated bilinearly between the pad's own cell centres, and 0 beyond them
// (off the pad nothing is pressed). A pattern centred at point x thus moves to motion(x).
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "algorithms/common/se2.hpp"
#include "algorithms/tactile/tactile_image.hpp"

namespace tactus {

class ImageWarper {
 public:
  // Throws std::invalid_argument if a pad's cell centres are not a regular (affine) grid or a pad
  // is a single cell (its cell size is then unknown).
  explicit ImageWarper(std::shared_ptr<const SensorLayout> layout);

  [[nodiscard]] const std::shared_ptr<const SensorLayout>& layout() const { return layout_; }

  // out = in moved by `motion`. `in` and `out` hold layout->total_cells() values and must not
  // overlap. Allocates nothing (usable in the control loop).
  void warp(const Eigen::Ref<const Eigen::VectorXd>& in, const Se2& motion,
            Eigen::Ref<Eigen::VectorXd> out) const;
  [[nodiscard]] TactileImage warp(const TactileImage& in, const Se2& motion) const;
  // Every column of `frames` (cells x n) moved by the same motion (the thesis localizes once, on
  // the first image of a series) or each by its own.
  [[nodiscard]] Eigen::MatrixXd warp_frames(const Eigen::MatrixXd& frames, const Se2& motion) const;
  [[nodiscard]] Eigen::MatrixXd warp_frames(const Eigen::MatrixXd& frames,
                                            const std::vector<Se2>& motions) const;

 private:
  struct PadGrid {
    Eigen::Vector2d origin_m;    // centre of cell (0, 0)
    Eigen::Matrix2d to_grid;     // hand-plane offset from origin -> (column, row), cell units
  };
  std::shared_ptr<const SensorLayout> layout_;
  std::vector<PadGrid> grids_;
};

// The motion that carries an object localized at `estimated` (its pose in the hand plane) to
// `reference`: reference * estimated^-1. Warping by it shows the image as if the object had
// been grasped at the reference pose.
Se2 alignment_motion(const Se2& estimated, const Se2& reference);

}  // namespace tactus
