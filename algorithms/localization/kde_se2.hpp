#pragma once
// A weighted Gaussian kernel density on R^2 x SO(2) (positions in metres, angles in radians).
// The kernel is exp(-u^2 / 2) with u^2 = |dp|^2 / h_p^2 + Theta(d_theta)^2 / h_theta^2, where
// Theta is the smallest angle between two directions, so 359 and 1 degree are 2 degrees apart.
// Used by the voting scheme (one density of all votes) and by PHOR (potentials and messages).
#include <cmath>
#include <cstdint>
#include <vector>

#include "algorithms/common/rng.hpp"
#include "algorithms/common/se2.hpp"

namespace tactus::localization {

struct Se2Bandwidth {
  double position_m = 0.01;
  double angle_rad = 0.17453292519943295;  // 10 degrees
};

class Se2Kde {
 public:
  explicit Se2Kde(Se2Bandwidth bandwidth = {}, double cutoff = 4.0);

  void reserve(std::size_t n);
  void clear();
  void add(const Se2& pose, double weight = 1.0);

  [[nodiscard]] std::size_t size() const { return x_.size(); }
  [[nodiscard]] bool empty() const { return x_.empty(); }
  [[nodiscard]] Se2 particle(std::size_t i) const { return {x_[i], y_[i], th_[i]}; }
  [[nodiscard]] double weight(std::size_t i) const { return w_[i]; }
  [[nodiscard]] double total_weight() const { return total_w_; }
  [[nodiscard]] const Se2Bandwidth& bandwidth() const { return h_; }
  // Particles farther than `cutoff` bandwidths are ignored (their kernel is below exp(-cutoff^2/2)).
  [[nodiscard]] double cutoff() const { return cutoff_; }

  // Squared normalized distance u^2 between two poses under this density's bandwidth.
  [[nodiscard]] double distance2(const Se2& a, const Se2& b) const;

  // sum_j w_j k(u_j) / sum_j w_j, in [0, 1].
  [[nodiscard]] double density(const Se2& at) const;
  // log of sum_j w_j k(u_j) / sum_j w_j, computed without underflow over all particles (no cutoff),
  // for importance weights of products of densities (the kernels' normalizing constant is the
  // same for every point, so it cancels when weights are normalized).
  [[nodiscard]] double log_density(const Se2& at) const;
  // log(density(at)): -infinity where no particle lies within the cutoff. Much faster than
  // log_density; the difference is below exp(-cutoff^2 / 2) relative.
  [[nodiscard]] double log_density_cutoff(const Se2& at) const { return std::log(density(at)); }

  // One mean-shift step from `at`: the kernel-weighted mean of the particles, angles averaged in
  // the tangent space at `at`. Returns `at` unchanged when no particle lies within the cutoff.
  [[nodiscard]] Se2 mean_shift_step(const Se2& at) const;

  // The particles within normalized distance `radius` of `center` (u <= radius), in ascending
  // index order; `out` is overwritten.
  void particles_within(const Se2& center, double radius, std::vector<std::uint32_t>& out) const;
  // density / mean_shift_step summed over `candidates` only (ascending indices). When they hold
  // every particle within the cutoff of `at`, the result is bit for bit that of the full sum:
  // the same terms are added in the same order, the others are skipped by both.
  [[nodiscard]] double density(const Se2& at, const std::vector<std::uint32_t>& candidates) const;
  [[nodiscard]] Se2 mean_shift_step(const Se2& at, const std::vector<std::uint32_t>& candidates) const;

  // A draw: a particle chosen by weight, plus Gaussian noise of the bandwidth.
  [[nodiscard]] Se2 sample(Rng& rng) const;
  // Index of a particle drawn by weight.
  [[nodiscard]] std::size_t sample_index(Rng& rng) const;

 private:
  Se2Bandwidth h_;
  double cutoff2_;
  double cutoff_;
  double inv_hp2_, inv_ht2_;
  std::vector<double> x_, y_, th_, w_, log_w_;
  std::vector<double> cumulative_;  // running sum of the weights, for sampling
  double total_w_ = 0.0;
};

}  // namespace tactus::localization
