#pragma once
// A time-ordered series of tactile images on one layout, stored as one matrix (a column per frame)
// so that similarity matrices, PCA and DTW can sweep over frames without copying.
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "algorithms/tactile/tactile_image.hpp"

namespace tactus {

struct TactileSeries {
  std::shared_ptr<const SensorLayout> layout;
  Eigen::VectorXd t_s;    // time stamp of each frame, seconds, non-decreasing
  Eigen::MatrixXd frames; // layout->total_cells() x size(): column k is frame k (kPa as
                          // recorded; unitless after standardization)

  TactileSeries() = default;
  TactileSeries(std::shared_ptr<const SensorLayout> l, Eigen::VectorXd times, Eigen::MatrixXd values);

  [[nodiscard]] int size() const { return static_cast<int>(frames.cols()); }
  [[nodiscard]] int cells() const { return static_cast<int>(frames.rows()); }
  [[nodiscard]] TactileImage image(int k) const { return TactileImage(layout, frames.col(k)); }

  // Stacks images (all on `layout`, same cell count) taken at `times`.
  static TactileSeries from_images(const std::vector<TactileImage>& images,
                                   const std::vector<double>& times);
};

// Frames of several series side by side (cells x total frames), e.g. all demonstrations of a task
// for one PCA or one similarity matrix. All series must have the same cell count.
Eigen::MatrixXd concatenate_frames(const std::vector<TactileSeries>& series);

}  // namespace tactus
