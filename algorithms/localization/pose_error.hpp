#pragma once
// Errors of a pose estimate against the truth, respecting the object's symmetry.
#include <cmath>

#include "algorithms/common/angles.hpp"
#include "algorithms/common/se2.hpp"

namespace tactus::localization {

// Smallest absolute angle (rad) between two object orientations when the object looks the same
// turned by multiples of `symmetry_rad` about its reference frame's origin (0: no symmetry).
// Wrap-around is respected: 359 and 1 degree are 2 degrees apart.
inline double symmetric_angle_error(double estimate, double truth, double symmetry_rad) {
  const double d = std::abs(angle_diff(estimate, truth));
  if (!(symmetry_rad > 0.0)) return d;
  const double r = std::fmod(d, symmetry_rad);   // in [0, symmetry)
  return std::min(r, symmetry_rad - r);
}

struct PoseError {
  double position_m = 0.0;  // |p_est - p_true| (the symmetry turns about the origin, so it
                            // leaves the position alone)
  double angle_rad = 0.0;   // symmetric_angle_error
};

inline PoseError pose_error(const Se2& estimate, const Se2& truth, double symmetry_rad) {
  return {std::hypot(estimate.x - truth.x, estimate.y - truth.y),
          symmetric_angle_error(estimate.theta, truth.theta, symmetry_rad)};
}

}  // namespace tactus::localization
