#pragma once
// Kernel similarity of tactile images (thesis section 3.3.2, after the kernel descriptors of Bo,
// Ren and Fox): an intensity kernel times a position kernel, summed over all pairs of cells of
// the same pad and over the pads,
//
//   K(P, Q) = sum_pads sum_{z, z'} exp(-gamma_c (P(z) - Q(z'))^2) exp(-gamma_p |z - z'|^2),
//
// where z = (row, column) of a cell in its own pad, in cell units. It tolerates images that are
// misaligned by a fraction of a cell, which pixel-by-pixel distances do not.
//
// The position kernel is a constant of the layout, precomputed once as a list of cell pairs with
// their weights. Pairs whose weight is below `position_cutoff` are left out: each left-out term
// is below the cutoff while K(P, P) >= cells, so the default 1e-16 changes K by less than
// cells * 1e-16 relative to the scale sqrt(K(P,P) K(Q,Q)) -- rounding level -- and roughly halves
// the work for 8 x 8 pads. Set it to 0 for the literal all-pairs sum.
#include <Eigen/Core>
#include <vector>

#include "algorithms/tactile/tactile_image.hpp"

namespace tactus {

struct KernelParams {
  double gamma_c = 1.0;             // intensity kernel, 1 / (value unit)^2: 1/kPa^2 on raw images
  double gamma_p = 2.0;             // position kernel, 1 / cell^2
  double position_cutoff = 1e-16;   // skip cell pairs whose position weight is below this, [0, 1)
};

class KernelSimilarity {
 public:
  // Throws std::invalid_argument for negative or non-finite gammas or a cutoff outside [0, 1).
  explicit KernelSimilarity(const SensorLayout& layout, KernelParams params = {});

  [[nodiscard]] const KernelParams& params() const { return params_; }
  [[nodiscard]] int cells() const { return cells_; }
  // Number of (z, z') terms of one K evaluation after the cutoff (2 x 64 x 64 = 8192 without it).
  [[nodiscard]] int pair_count() const { return static_cast<int>(pair_cell_.size()); }

  // K of two images given as value vectors (pad-major, as TactileImage::pressure_kpa).
  // Allocates nothing.
  [[nodiscard]] double operator()(const Eigen::Ref<const Eigen::VectorXd>& p,
                                  const Eigen::Ref<const Eigen::VectorXd>& q) const;
  [[nodiscard]] double operator()(const TactileImage& p, const TactileImage& q) const {
    return (*this)(p.pressure_kpa, q.pressure_kpa);
  }

  // The symmetric n x n similarity matrix of the columns of `frames` (cells x n). Its entries
  // equal operator() up to rounding (the sum is taken in a different order).
  [[nodiscard]] Eigen::MatrixXd matrix(const Eigen::MatrixXd& frames) const;

  // K between every column of `a` (cells x n) and every column of `b` (cells x m): n x m. With
  // band >= 0 only entries with |i - j| <= band are computed, the others are left 0 (for DTW).
  [[nodiscard]] Eigen::MatrixXd cross(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                                      int band = -1) const;

 private:
  // K of image `p` against frames j0 .. j0 + count - 1 of `b`, added into acc[0 .. count).
  void accumulate_against(const double* p, const Eigen::MatrixXd& b_by_cell,
                          const Eigen::MatrixXd& b_gauss, Eigen::Index j0, int count, double* acc,
                          double* zero_weight) const;
  void check_frames(const Eigen::MatrixXd& frames, const char* what) const;

  KernelParams params_;
  int cells_ = 0;
  // Position kernel as pair lists: the pairs of cell a are pair_begin_[a] .. pair_begin_[a + 1] - 1,
  // pairing a with cell pair_cell_[k] at weight pair_weight_[k] (global cell indices).
  std::vector<int> pair_begin_;
  std::vector<int> pair_first_;  // a of each pair (for the single-pair sum)
  std::vector<int> pair_cell_;
  std::vector<double> pair_weight_;
  // The lower clamp of the exponent, kept in a member (not a literal) so that the compiler cannot
  // specialize the vector loops on it and turn the clamp into a branch.
  double lowest_exponent_ = -708.0;
};

}  // namespace tactus
