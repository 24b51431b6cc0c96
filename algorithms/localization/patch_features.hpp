#pragma once
// Observations of a tactile image (thesis 2.1-2.3): every cell whose pressure exceeds a threshold
// becomes one observation at the cell's centre in the hand plane, described by the intensities of
// the 3 x 3 patch around it (its appearance) and by the strongest gradient orientation of that
// patch. All pads contribute, each with its own cell centres, so the half-cell shift between the
// two pads of the thesis gripper raises the effective resolution.
#include <Eigen/Core>
#include <vector>

#include "algorithms/common/se2.hpp"
#include "algorithms/tactile/tactile_image.hpp"

namespace tactus::localization {

inline constexpr int kPatchCells = 9;  // 3 x 3
using Appearance = Eigen::Matrix<double, kPatchCells, 1>;  // kPa, row-major over the patch

struct Observation {
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();  // cell centre in the hand plane
  double theta = 0.0;      // strongest gradient orientation of the patch (rad, hand plane)
  double gradient_kpa_per_m = 0.0;  // its magnitude
  Appearance appearance_kpa = Appearance::Zero();
  int pad = 0, row = 0, col = 0;

  // The observation as a frame of the hand plane (origin at the cell, x along the gradient).
  [[nodiscard]] Se2 frame() const { return {position_m.x(), position_m.y(), theta}; }
};

struct FeatureParams {
  double threshold_kpa = 2.0;  // a cell is observed when its pressure is strictly above this
};

// Observations of one image, pad by pad, row-major within a pad (a deterministic order).
std::vector<Observation> extract_observations(const TactileImage& image, const FeatureParams& params);

// The 3 x 3 patch around cell (row, col) of `pad`. Cells beyond the pad's border repeat the
// nearest border cell: a handle usually continues beyond the pad, and zero padding would make
// every pad border look like the end of an object.
Appearance patch_around(const TactileImage& image, int pad, int row, int col);

// Hand-plane pressure gradient (kPa/m) of a patch centred on cell (row, col) of `pad`, from the
// Sobel operator in cell-index space mapped to metres through the pad's local cell spacing (so
// calibrated, unequal pitches in x and y are handled).
Eigen::Vector2d patch_gradient(const TactileImage& image, int pad, int row, int col,
                               const Appearance& patch);

}  // namespace tactus::localization
