#pragma once
// An orbit camera: it looks at a target point from `distance_m` away, at `yaw_deg` about the world
// z axis (0: camera on the -y side looking towards +y) and `pitch_deg` above the horizontal. World
// z is up. Orbit, pan and zoom are the operations of the studio's viewport; the same camera gives
// the view and projection matrices for drawing and the rays for picking and dragging. No OpenGL.
#include <Eigen/Geometry>

#include "engine/render/mesh.hpp"

namespace tactus::render {

struct Viewport {
  int x = 0, y = 0;           // origin in pixels, top-left of the window (y down)
  int width = 1, height = 1;  // pixels
  [[nodiscard]] double aspect() const { return height > 0 ? static_cast<double>(width) / height : 1.0; }
  [[nodiscard]] bool contains(double px, double py) const {
    return px >= x && py >= y && px < x + width && py < y + height;
  }
};

class OrbitCamera {
 public:
  Eigen::Vector3d target{0.0, 0.0, 0.9};
  double yaw_deg = -30.0;
  double pitch_deg = 20.0;
  double distance_m = 0.9;
  double fov_y_deg = 45.0;
  double near_m = 0.01;
  double far_m = 40.0;

  [[nodiscard]] Eigen::Vector3d eye() const;
  [[nodiscard]] Eigen::Vector3d forward() const;  // unit, from the eye towards the target
  [[nodiscard]] Eigen::Vector3d right() const;    // unit, screen right
  [[nodiscard]] Eigen::Vector3d up() const;       // unit, screen up

  [[nodiscard]] Eigen::Matrix4d view() const;
  [[nodiscard]] Eigen::Matrix4d projection(double aspect) const;

  // The ray through pixel (px, py) of `vp` (window pixels, y down).
  [[nodiscard]] Ray ray(const Viewport& vp, double px, double py) const;
  // Pixel of a world point (window pixels, y down); nullopt behind the camera.
  [[nodiscard]] std::optional<Eigen::Vector2d> project(const Viewport& vp, const Eigen::Vector3d& p) const;
  // World length of one pixel at depth `depth_m` along the view axis.
  [[nodiscard]] double metres_per_pixel(const Viewport& vp, double depth_m) const;

  // Mouse operations, in pixels of mouse motion (dx right, dy down) or wheel steps.
  void orbit(double dx_px, double dy_px);
  void pan(const Viewport& vp, double dx_px, double dy_px);
  void zoom(double wheel_steps);

  // Looks at the gripper's working area: target midway between `hand` and the surface below it.
  static OrbitCamera framing(const Eigen::Vector3d& hand, double surface_z_m);
};

}  // namespace tactus::render
