#include "engine/render/camera.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace tactus::render {

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
}

Eigen::Vector3d OrbitCamera::forward() const {
  const double y = yaw_deg * kDeg, p = pitch_deg * kDeg;
  // Camera sits at target - distance * forward; yaw 0 puts it on the -y side looking +y.
  return Eigen::Vector3d(std::sin(y) * std::cos(p), std::cos(y) * std::cos(p), -std::sin(p));
}

Eigen::Vector3d OrbitCamera::eye() const { return target - distance_m * forward(); }

Eigen::Vector3d OrbitCamera::right() const {
  return forward().cross(Eigen::Vector3d::UnitZ()).normalized();
}

Eigen::Vector3d OrbitCamera::up() const { return right().cross(forward()).normalized(); }

Eigen::Matrix4d OrbitCamera::view() const {
  const Eigen::Vector3d f = forward(), r = right(), u = up(), e = eye();
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = r.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -r.dot(e);
  m(1, 3) = -u.dot(e);
  m(2, 3) = f.dot(e);
  return m;
}

Eigen::Matrix4d OrbitCamera::projection(double aspect) const {
  const double t = 1.0 / std::tan(0.5 * fov_y_deg * kDeg);
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  m(0, 0) = t / aspect;
  m(1, 1) = t;
  m(2, 2) = -(far_m + near_m) / (far_m - near_m);
  m(2, 3) = -2.0 * far_m * near_m / (far_m - near_m);
  m(3, 2) = -1.0;
  return m;
}

Ray OrbitCamera::ray(const Viewport& vp, double px, double py) const {
  const double nx = 2.0 * (px - vp.x) / vp.width - 1.0;
  const double ny = 1.0 - 2.0 * (py - vp.y) / vp.height;
  const double t = std::tan(0.5 * fov_y_deg * kDeg);
  const Eigen::Vector3d d = forward() + nx * t * vp.aspect() * right() + ny * t * up();
  return {eye(), d.normalized()};
}

std::optional<Eigen::Vector2d> OrbitCamera::project(const Viewport& vp, const Eigen::Vector3d& p) const {
  const Eigen::Vector4d clip = projection(vp.aspect()) * view() * p.homogeneous();
  if (clip.w() <= 1e-9) return std::nullopt;
  const double nx = clip.x() / clip.w(), ny = clip.y() / clip.w();
  return Eigen::Vector2d(vp.x + 0.5 * (nx + 1.0) * vp.width, vp.y + 0.5 * (1.0 - ny) * vp.height);
}

double OrbitCamera::metres_per_pixel(const Viewport& vp, double depth_m) const {
  return 2.0 * depth_m * std::tan(0.5 * fov_y_deg * kDeg) / std::max(1, vp.height);
}

void OrbitCamera::orbit(double dx_px, double dy_px) {
  yaw_deg += 0.3 * dx_px;
  pitch_deg = std::clamp(pitch_deg + 0.3 * dy_px, -89.0, 89.0);
  yaw_deg = std::remainder(yaw_deg, 360.0);
}

void OrbitCamera::pan(const Viewport& vp, double dx_px, double dy_px) {
  const double s = metres_per_pixel(vp, distance_m);
  target += s * (-dx_px * right() + dy_px * up());
}

void OrbitCamera::zoom(double wheel_steps) {
  distance_m = std::clamp(distance_m * std::pow(0.85, wheel_steps), 0.08, 15.0);
}

OrbitCamera OrbitCamera::framing(const Eigen::Vector3d& hand, double surface_z_m) {
  OrbitCamera c;
  // The palm sits about 20 cm above the hand origin: aim a little above the midpoint.
  const double z = std::isfinite(surface_z_m) && surface_z_m > -0.5 ? 0.5 * (hand.z() + surface_z_m) + 0.05
                                                                    : hand.z() - 0.05;
  c.target = Eigen::Vector3d(hand.x(), hand.y(), z);
  c.distance_m = 1.25;
  return c;
}

}  // namespace tactus::render
