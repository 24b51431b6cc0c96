#include "app/viewport_controller.hpp"

namespace tactus::app {

namespace {
constexpr double kReachM = 0.15;  // objects whose frame is this close to the hand count as held
}

DragMode ViewportController::mode_for(const Modifiers& mods) {
  if (mods.ctrl) return DragMode::kYaw;
  if (mods.shift) return DragMode::kViewAxis;
  return DragMode::kViewPlane;
}

std::optional<render::PickHit> ViewportController::pick_grabbable(const render::OrbitCamera& camera,
                                                                  const render::Viewport& viewport,
                                                                  const Eigen::Vector2d& mouse_px,
                                                                  const world::World& world,
                                                                  const robot::ArmSim* arm) {
  const Eigen::Vector3d hand = world.gripper().hand_pose().translation();
  const render::BodyFilter grabbable = [&hand](const world::SimBody& b) {
    if (render::is_gripper(b)) return true;
    return b.kind == world::BodyKind::kObject && (b.frame_pose().translation() - hand).norm() < kReachM;
  };
  static const std::vector<render::PlacedPart> kNoArm;
  return render::pick(world, camera.ray(viewport, mouse_px.x(), mouse_px.y()), meshes_, grabbable,
                      arm != nullptr ? arm_visuals_.place(*arm) : kNoArm);
}

void ViewportController::update(const PointerState& p, bool ui_has_mouse, const render::Viewport& viewport,
                                render::OrbitCamera& camera, TeachController& teach, const world::World& world,
                                const robot::ArmSim* arm) {
  const PointerState prev = have_last_ ? last_ : p;
  const Eigen::Vector2d delta = p.position_px - prev.position_px;
  const bool inside = viewport.contains(p.position_px.x(), p.position_px.y());
  const bool free = inside && !ui_has_mouse;

  if (gesture_ == Gesture::kDrag && !teach.dragging()) gesture_ = Gesture::kNone;  // ended elsewhere

  // Gestures in progress.
  switch (gesture_) {
    case Gesture::kDrag:
      if (!p.left) {
        teach.end_drag();
        gesture_ = Gesture::kNone;
      } else {
        teach.drag_to(camera, viewport, p.position_px, mode_for(p.mods));
      }
      break;
    case Gesture::kOrbit:
      if (!p.left) {
        gesture_ = Gesture::kNone;
      } else {
        camera.orbit(delta.x(), delta.y());
      }
      break;
    case Gesture::kPan:
      if (!p.left && !p.right && !p.middle) {
        gesture_ = Gesture::kNone;
      } else {
        camera.pan(viewport, delta.x(), delta.y());
      }
      break;
    case Gesture::kNone:
      break;
  }

  // New presses.
  hovered_ = nullptr;
  if (gesture_ == Gesture::kNone && free) {
    const auto hit = pick_grabbable(camera, viewport, p.position_px, world, arm);
    if (hit) hovered_ = hit->body;
    const bool left_pressed = p.left && !prev.left;
    const bool other_pressed = (p.right && !prev.right) || (p.middle && !prev.middle);
    if (left_pressed && hit) {
      teach.begin_drag(camera, viewport, p.position_px, hit->point, mode_for(p.mods));
      gesture_ = Gesture::kDrag;
    } else if (left_pressed) {
      gesture_ = p.mods.shift ? Gesture::kPan : Gesture::kOrbit;
    } else if (other_pressed) {
      gesture_ = Gesture::kPan;
    }
    if (p.wheel != 0.0) camera.zoom(p.wheel);
  }
  last_ = p;
  have_last_ = true;
}

void ViewportController::cancel(TeachController& teach) {
  if (teach.dragging()) teach.cancel_drag();
  gesture_ = Gesture::kNone;
}

}  // namespace tactus::app
