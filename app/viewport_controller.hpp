#pragma once
// The 3D viewport's mouse handling, without any GUI library: a press on the gripper (or the tool
// it holds) starts a teaching drag, a press elsewhere orbits the camera (Shift: pans), the right
// or middle button pans, the wheel zooms. Fed one PointerState per frame. No GUI code.
#include <optional>

#include "app/input.hpp"
#include "app/teach_controller.hpp"
#include "engine/render/camera.hpp"
#include "engine/render/picking.hpp"

namespace tactus::app {

enum class Gesture { kNone, kOrbit, kPan, kDrag };

class ViewportController {
 public:
  ViewportController() = default;

  // `ui_has_mouse`: the GUI owns the mouse this frame (over a panel, or a widget is active); a
  // gesture already running continues regardless. `arm`: the arm carrying the gripper, if any.
  void update(const PointerState& pointer, bool ui_has_mouse, const render::Viewport& viewport,
              render::OrbitCamera& camera, TeachController& teach, const world::World& world,
              const robot::ArmSim* arm = nullptr);
  void cancel(TeachController& teach);  // Escape

  [[nodiscard]] Gesture gesture() const { return gesture_; }
  [[nodiscard]] const world::SimBody* hovered() const { return hovered_; }  // grabbable body under the mouse
  [[nodiscard]] render::MeshCache& meshes() { return meshes_; }

  // What a press at `mouse_px` would grab: the gripper, or an object within reach of the hand.
  // The arm's links are not grabbed (a press on them orbits) and hide what lies behind them.
  [[nodiscard]] std::optional<render::PickHit> pick_grabbable(const render::OrbitCamera& camera,
                                                              const render::Viewport& viewport,
                                                              const Eigen::Vector2d& mouse_px,
                                                              const world::World& world,
                                                              const robot::ArmSim* arm = nullptr);

 private:
  static DragMode mode_for(const Modifiers& mods);

  Gesture gesture_ = Gesture::kNone;
  PointerState last_;
  bool have_last_ = false;
  const world::SimBody* hovered_ = nullptr;
  render::MeshCache meshes_;
  render::RobotVisualsCache arm_visuals_;
};

}  // namespace tactus::app
