#pragma once
// The parallel gripper: a palm driven through a Cartesian impedance towards a commanded 6-DoF hand
// pose, and two jaws on prismatic joints that close with a set force. Each jaw carries a tactile
// pad: a 16 x 16 cm sensitive area on 5 mm of compliant foam (soft Bullet contacts, so objects sink
// a few millimetres into it and the tactile model can read that penetration).
//
// Hand frame: origin at the grasp centre midway between the pad surfaces; x along the pads' columns,
// y along their rows towards the fingertips, z the closing axis from pad 0 to pad 1.
#include <Eigen/Geometry>
#include <array>

#include "engine/scene/scene_spec.hpp"
#include "engine/world/sim_body.hpp"

class btDiscreteDynamicsWorld;
class btGeneric6DofSpring2Constraint;

namespace tactus::world {

class PadTorsion;

struct GripperParams {
  double pad_size_x_m = 0.16;
  double pad_size_y_m = 0.16;
  double foam_thickness_m = 0.005;
  Eigen::Vector2d pad_shift_m{0.010, 0.0};   // pad 1 centre minus pad 0 centre, hand plane
  double foam_stiffness_n_per_m = 1500.0;    // per Bullet contact point
  double foam_damping_ns_per_m = 30.0;
  double pad_friction = 1.0;
  double backing_thickness_m = 0.008;
  double jaw_mass_kg = 0.25;
  double palm_mass_kg = 1.0;
  Eigen::Vector3d palm_size_m{0.22, 0.04, 0.18};  // along hand x, y, z
  // Long fingers: the jaws' backing plates run 11 cm past the pads' upper edge to the palm, so a
  // handle pointing towards the palm passes between them instead of hitting it.
  double palm_gap_m = 0.11;
  double max_opening_m = 0.12;
  double jaw_damping_ns_per_m = 25.0;    // on each jaw's slide velocity
  double sync_stiffness_n_per_m = 4000;  // keeps the jaws symmetric, like a rack and pinion
  double sync_damping_ns_per_m = 40;
  double open_gain_n_per_m = 1500;       // position control while opening
  double max_force_n = 120.0;            // impedance force limit (a person's drag never jerks)
  double max_torque_nm = 10.0;
};

// The gripper of a scene: the built-in parameters, with the shape a [gripper] urdf gives.
void apply_geometry(GripperParams& params, const scene::GripperGeometry& geometry);

class Gripper {
 public:
  // Creates the palm and jaws (bodies appended to `bodies`) with the hand at `hand_pose`.
  Gripper(btDiscreteDynamicsWorld& dynamics, std::vector<std::unique_ptr<SimBody>>& bodies,
          const GripperParams& params, const scene::GripperSpec& spec);
  ~Gripper();
  Gripper(const Gripper&) = delete;
  Gripper& operator=(const Gripper&) = delete;

  // Commands.
  void set_target(const Eigen::Isometry3d& hand_target) { target_ = hand_target; }
  [[nodiscard]] const Eigen::Isometry3d& target() const { return target_; }
  void close() { closing_ = true; }
  void open(double opening_m);
  [[nodiscard]] bool closing() const { return closing_; }
  // Moves the jaws instantly to `opening_m` (at rest relative to the palm); for setting up grasps.
  void snap_opening(double opening_m);
  void set_grip_force(double force_n) { grip_force_n_ = force_n; }
  [[nodiscard]] double grip_force_n() const { return grip_force_n_; }
  void set_impedance(const scene::ImpedanceSpec& imp) { impedance_ = imp; }
  [[nodiscard]] const scene::ImpedanceSpec& impedance() const { return impedance_; }

  // State.
  [[nodiscard]] Eigen::Isometry3d hand_pose() const;
  [[nodiscard]] Eigen::Vector3d hand_linear_velocity() const;
  [[nodiscard]] double opening_m() const;            // distance of the undeformed pad surfaces
  [[nodiscard]] double jaw_travel_m(int jaw) const;  // pad surface distance from the hand plane
  // Pad surface frame in the world: origin at the pad centre on the undeformed foam surface,
  // axes parallel to the hand frame's (so z points from pad 0 to pad 1 for both pads).
  [[nodiscard]] Eigen::Isometry3d pad_surface_pose(int pad) const;
  [[nodiscard]] Eigen::Vector3d pad_inward_normal(int pad) const;  // world, towards the other pad
  // Specific force of each jaw (what an accelerometer reads), in the hand frame, m/s^2.
  [[nodiscard]] const Eigen::Vector3d& jaw_specific_force(int jaw) const { return specific_force_[jaw]; }

  [[nodiscard]] SimBody& palm() { return *palm_; }
  [[nodiscard]] SimBody& jaw(int i) { return *jaws_[i]; }
  [[nodiscard]] const SimBody& palm() const { return *palm_; }
  [[nodiscard]] const SimBody& jaw(int i) const { return *jaws_[i]; }
  [[nodiscard]] const GripperParams& params() const { return params_; }

  // Called by World around every physics step.
  void pre_step(double dt);
  void post_step(double dt, const Eigen::Vector3d& gravity);

 private:
  // Sets each pad's torsional friction row from the contacts Bullet found in the last step.
  void update_pad_torsion();
  PadTorsion& pad_torsion(int jaw, btRigidBody& object);

  GripperParams params_;
  btDiscreteDynamicsWorld& dynamics_;
  SimBody* palm_ = nullptr;
  std::array<SimBody*, 2> jaws_{};
  std::array<std::unique_ptr<btGeneric6DofSpring2Constraint>, 2> slides_;
  Eigen::Isometry3d palm_frame_in_hand_;            // palm body frame w.r.t. hand frame
  std::array<Eigen::Isometry3d, 2> jaw_frame_in_hand_rest_;  // at zero travel
  Eigen::Isometry3d target_;
  scene::ImpedanceSpec impedance_;
  double grip_force_n_;
  bool closing_;
  double open_target_m_;
  std::array<Eigen::Vector3d, 2> last_velocity_;
  std::array<Eigen::Vector3d, 2> specific_force_;
  struct TorsionRow {
    int jaw;
    const btRigidBody* object;
    std::unique_ptr<PadTorsion> constraint;
  };
  std::vector<TorsionRow> torsion_;  // one per jaw and object it has touched, in order of first touch
};

}  // namespace tactus::world
