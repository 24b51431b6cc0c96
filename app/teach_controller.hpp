#pragma once
// Kinesthetic teaching with a mouse: the person presses on the gripper and drags it. The mouse
// moves a "desired" hand pose; the gripper's Cartesian impedance target follows it, and the hand
// follows the target physically, so pushing a held tool into the table makes real contact and
// real tactile signals.
//
// - View-plane drag: the grabbed point stays under the mouse, in the plane through it that faces
//   the camera.
// - View-axis drag (Shift): mouse up pushes the hand away from the camera along the view axis,
//   down pulls it closer, by the length of a pixel at the grabbed point's depth.
// - Yaw drag (Ctrl): mouse right turns the hand about the world vertical through its origin.
//
// Compliance: the controller never fights the hand. On grabbing, the desired pose starts where the
// hand *is* (not where an old target was); during the drag the commanded target stays within a
// leash of `max_lead_m` of the actual hand, so when the hand is blocked (tool on the table) the
// press force is bounded by stiffness x leash, and the hand never springs back on release: on
// letting go the target is set to where the hand is. Jaws: open to an opening, close with the grip
// force. No GUI code.
#include <Eigen/Geometry>

#include "app/sim_session.hpp"
#include "engine/render/camera.hpp"

namespace tactus::app {

enum class DragMode { kViewPlane, kViewAxis, kYaw };

const char* drag_mode_name(DragMode mode);

struct TeachSettings {
  double max_lead_m = 0.04;         // leash between commanded target and hand
  double yaw_deg_per_px = 0.4;      // yaw drag sensitivity
  double axis_gain = 1.0;           // view-axis drag: pixels of mouse = this many pixel-lengths of motion
  double open_opening_m = 0.08;     // "open" opens to this
  bool hold_target_on_release = false;  // keep pressing after letting go (else: target = hand)
};

struct DragStats {
  int drags = 0;
  double max_desired_offset_m = 0.0;  // largest distance of the desired pose from the drag start
  double max_lead_m = 0.0;            // largest commanded target - hand distance seen
};

class TeachController {
 public:
  explicit TeachController(SimSession& session, TeachSettings settings = {});
  ~TeachController();
  TeachController(const TeachController&) = delete;
  TeachController& operator=(const TeachController&) = delete;

  // Grab the gripper at `grab_point_m` (world) with the mouse at `mouse_px` (window pixels).
  void begin_drag(const render::OrbitCamera& camera, const render::Viewport& viewport,
                  const Eigen::Vector2d& mouse_px, const Eigen::Vector3d& grab_point_m, DragMode mode);
  // The mouse is now at `mouse_px`; `mode` may change mid-drag (modifier pressed or released).
  void drag_to(const render::OrbitCamera& camera, const render::Viewport& viewport,
               const Eigen::Vector2d& mouse_px, DragMode mode);
  void end_drag();
  void cancel_drag();  // Escape: back to where the drag started (the hand follows)

  [[nodiscard]] bool dragging() const { return dragging_; }
  [[nodiscard]] DragMode mode() const { return mode_; }
  [[nodiscard]] const Eigen::Isometry3d& desired() const { return desired_; }
  [[nodiscard]] const Eigen::Vector3d& grab_point() const { return grab_; }  // where the mouse holds

  // Jaws.
  void open_jaws(double opening_m = -1.0);  // < 0: settings().open_opening_m
  void close_jaws();
  void toggle_jaws();
  void set_grip_force(double force_n);  // clamped to 0.5 .. 100 N
  [[nodiscard]] double grip_force_n() const;

  [[nodiscard]] TeachSettings& settings() { return settings_; }
  [[nodiscard]] const DragStats& stats() const { return stats_; }

  // Applies the leash; the session calls this before every physics step.
  void pre_step(world::World& world);

 private:
  void reanchor(const render::OrbitCamera& camera, const render::Viewport& viewport,
                const Eigen::Vector2d& mouse_px, DragMode mode);
  void command(world::World& world);

  SimSession& session_;
  TeachSettings settings_;
  long long generation_ = -1;
  bool dragging_ = false;
  int hook_ = 0;  // our pre-step hook in the session
  DragMode mode_ = DragMode::kViewPlane;
  Eigen::Isometry3d start_ = Eigen::Isometry3d::Identity();   // desired pose at the last anchor
  Eigen::Isometry3d origin_ = Eigen::Isometry3d::Identity();  // hand pose when the drag began
  Eigen::Isometry3d desired_ = Eigen::Isometry3d::Identity();
  Eigen::Vector3d grab_ = Eigen::Vector3d::Zero();    // grabbed point, moves with the desired pose
  Eigen::Vector3d anchor_grab_ = Eigen::Vector3d::Zero();
  Eigen::Vector2d anchor_mouse_ = Eigen::Vector2d::Zero();
  DragStats stats_;
};

}  // namespace tactus::app
