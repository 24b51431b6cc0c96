#include "app/teach_controller.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace tactus::app {

const char* drag_mode_name(DragMode mode) {
  switch (mode) {
    case DragMode::kViewPlane:
      return "move in view plane";
    case DragMode::kViewAxis:
      return "move along view axis";
    case DragMode::kYaw:
      return "turn about vertical";
  }
  return "?";
}

TeachController::TeachController(SimSession& session, TeachSettings settings)
    : session_(session), settings_(settings) {
  hook_ = session_.add_pre_step_hook([this](world::World& w) { pre_step(w); });
}

TeachController::~TeachController() { session_.remove_pre_step_hook(hook_); }

void TeachController::begin_drag(const render::OrbitCamera& camera, const render::Viewport& viewport,
                                 const Eigen::Vector2d& mouse_px, const Eigen::Vector3d& grab_point_m,
                                 DragMode mode) {
  world::World& w = session_.world();
  generation_ = session_.generation();
  origin_ = w.gripper().hand_pose();
  desired_ = origin_;
  grab_ = grab_point_m;
  dragging_ = true;
  ++stats_.drags;
  reanchor(camera, viewport, mouse_px, mode);
  command(w);
}

void TeachController::reanchor(const render::OrbitCamera& /*camera*/, const render::Viewport& /*viewport*/,
                               const Eigen::Vector2d& mouse_px, DragMode mode) {
  mode_ = mode;
  start_ = desired_;
  anchor_grab_ = grab_;
  anchor_mouse_ = mouse_px;
}

void TeachController::drag_to(const render::OrbitCamera& camera, const render::Viewport& viewport,
                              const Eigen::Vector2d& mouse_px, DragMode mode) {
  if (!dragging_) return;
  if (generation_ != session_.generation()) {  // the world was replaced under the hand
    dragging_ = false;
    return;
  }
  if (mode != mode_) reanchor(camera, viewport, mouse_px, mode);
  const Eigen::Vector2d d = mouse_px - anchor_mouse_;
  desired_ = start_;
  switch (mode_) {
    case DragMode::kViewPlane: {
      // Intersect the mouse ray with the plane through the grabbed point facing the camera.
      const render::Ray ray = camera.ray(viewport, mouse_px.x(), mouse_px.y());
      const Eigen::Vector3d n = camera.forward();
      const double denom = ray.direction.dot(n);
      if (std::abs(denom) < 1e-9) break;
      const double t = (anchor_grab_ - ray.origin).dot(n) / denom;
      if (t <= 0) break;
      desired_.translation() = start_.translation() + (ray.at(t) - anchor_grab_);
      break;
    }
    case DragMode::kViewAxis: {
      const double depth = (anchor_grab_ - camera.eye()).dot(camera.forward());
      const double step = camera.metres_per_pixel(viewport, std::max(depth, camera.near_m));
      desired_.translation() = start_.translation() + camera.forward() * (-d.y() * step * settings_.axis_gain);
      break;
    }
    case DragMode::kYaw: {
      const double angle = d.x() * settings_.yaw_deg_per_px * std::numbers::pi / 180.0;
      desired_.linear() = Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix() * start_.linear();
      break;
    }
  }
  grab_ = anchor_grab_ + (desired_.translation() - start_.translation());
  stats_.max_desired_offset_m =
      std::max(stats_.max_desired_offset_m, (desired_.translation() - origin_.translation()).norm());
  command(session_.world());
}

void TeachController::end_drag() {
  if (!dragging_) return;
  dragging_ = false;
  if (generation_ != session_.generation()) return;
  world::World& w = session_.world();
  if (!settings_.hold_target_on_release) w.gripper().set_target(w.gripper().hand_pose());
}

void TeachController::cancel_drag() {
  if (!dragging_) return;
  desired_ = origin_;
  command(session_.world());
  dragging_ = false;
}

void TeachController::command(world::World& w) {
  // Leash the target to the hand: the position error (and so the force) stays bounded.
  const Eigen::Isometry3d hand = w.gripper().hand_pose();
  Eigen::Isometry3d target = desired_;
  Eigen::Vector3d lead = desired_.translation() - hand.translation();
  if (lead.norm() > settings_.max_lead_m) lead *= settings_.max_lead_m / lead.norm();
  target.translation() = hand.translation() + lead;
  stats_.max_lead_m = std::max(stats_.max_lead_m, lead.norm());
  w.gripper().set_target(target);
}

void TeachController::pre_step(world::World& w) {
  if (dragging_ && generation_ == session_.generation()) command(w);
}

void TeachController::open_jaws(double opening_m) {
  session_.world().gripper().open(opening_m < 0 ? settings_.open_opening_m : opening_m);
}

void TeachController::close_jaws() { session_.world().gripper().close(); }

void TeachController::toggle_jaws() {
  if (session_.world().gripper().closing()) {
    open_jaws();
  } else {
    close_jaws();
  }
}

void TeachController::set_grip_force(double force_n) {
  session_.world().gripper().set_grip_force(std::clamp(std::isfinite(force_n) ? force_n : 15.0, 0.5, 100.0));
}

double TeachController::grip_force_n() const { return session_.world().gripper().grip_force_n(); }

}  // namespace tactus::app
