#pragma once
#include <cmath>
#include <numbers>

namespace tactus {

inline constexpr double kPi = std::numbers::pi;

constexpr double deg_to_rad(double deg) { return deg * kPi / 180.0; }
constexpr double rad_to_deg(double rad) { return rad * 180.0 / kPi; }

// Wraps an angle to (-pi, pi].
inline double wrap_angle(double rad) {
  double a = std::remainder(rad, 2.0 * kPi);  // in [-pi, pi]
  if (a <= -kPi) a += 2.0 * kPi;
  return a;
}

// Signed smallest rotation taking `from` to `to`, in (-pi, pi]; |angle_diff| is the smallest
// angle between the two directions (359 deg and 1 deg are 2 deg apart).
inline double angle_diff(double to, double from) { return wrap_angle(to - from); }

}  // namespace tactus
