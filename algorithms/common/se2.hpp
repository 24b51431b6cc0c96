#pragma once
// A rigid motion of the hand plane: rotation by `theta` (radians, counter-clockwise from +x)
// followed by translation (x, y) in metres.
#include <Eigen/Core>
#include <cmath>

#include "algorithms/common/angles.hpp"

namespace tactus {

struct Se2 {
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;

  static Se2 identity() { return {}; }

  [[nodiscard]] Eigen::Vector2d translation() const { return {x, y}; }
  [[nodiscard]] Eigen::Matrix2d rotation() const {
    const double c = std::cos(theta), s = std::sin(theta);
    Eigen::Matrix2d r;
    r << c, -s, s, c;
    return r;
  }
  [[nodiscard]] Eigen::Vector2d apply(const Eigen::Vector2d& p) const {
    const double c = std::cos(theta), s = std::sin(theta);
    return {c * p.x() - s * p.y() + x, s * p.x() + c * p.y() + y};
  }
  // (this * other)(p) = this(other(p))
  [[nodiscard]] Se2 operator*(const Se2& other) const {
    const Eigen::Vector2d t = apply(other.translation());
    return {t.x(), t.y(), wrap_angle(theta + other.theta)};
  }
  [[nodiscard]] Se2 inverse() const {
    const double c = std::cos(theta), s = std::sin(theta);
    return {-(c * x + s * y), -(-s * x + c * y), wrap_angle(-theta)};
  }
};

}  // namespace tactus
