#pragma once
// A URDF arm in the Bullet world carrying the gripper at its flange, controlled as the thesis's
// arm was: gravity compensation plus a Cartesian impedance at the end effector (the hand frame)
// mapped to joint torques by J^T F, a null-space term that pulls the posture towards a rest
// posture (the elbow stays where it was), and joint limits respected (Bullet hinge limits, and
// a stiff repulsion within a margin of each limit in the controller).
//
// The links are rigid bodies joined by hinge constraints (the World is a btDiscreteDynamicsWorld);
// fixed joints merge a link into its parent's body. The arm attaches to an existing World
// through its public interface: it is placed by inverse kinematics under the gripper where the
// scene put it, the palm is welded to the flange, and the arm takes over the gripper's Cartesian
// impedance (target and gains stay the gripper's commands, so tasks that steer the floating
// gripper steer the arm unchanged; the gripper's own palm force is set to zero). Arm links collide
// with the static scenery only (table, elevation, ramp), not with objects, the gripper or each
// other. Revolute and continuous joints only (the arm's).
#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "engine/robot/robot_model.hpp"
#include "engine/scene/scene_spec.hpp"
#include "engine/world/sim_body.hpp"

class btTypedConstraint;
class btHingeConstraint;

namespace tactus::world {
class World;
}

namespace tactus::robot {

struct ArmControlParams {
  double null_stiffness_nm_per_rad = 20.0;   // rest-posture pull, projected into the null space
  double null_damping_nms_per_rad = 2.0;
  double limit_margin_rad = 0.1;             // the controller's repulsion starts this far from a limit
  double limit_stiffness_nm_per_rad = 400.0;
  double limit_damping_nms_per_rad = 5.0;
  double max_force_n = 120.0;  // impedance force and torque limits, as the floating gripper's
  double max_torque_nm = 10.0;
  // Solver iterations of the joints' hinge constraints (0: the scene's physics.solver_iterations).
  int joint_solver_iterations = 0;
};

class ArmSim {
 public:
  // `base_pose`: the base link in the world. `rest_q`: the rest posture and the start of the
  // inverse kinematics that puts the flange above the gripper (InputError if unreachable).
  ArmSim(world::World& world, RobotModel model, const Eigen::Isometry3d& base_pose, const Eigen::VectorXd& rest_q,
         const std::string& flange_link, const ArmControlParams& params = {});
  ~ArmSim();
  ArmSim(const ArmSim&) = delete;
  ArmSim& operator=(const ArmSim&) = delete;

  [[nodiscard]] const RobotModel& model() const { return model_; }
  [[nodiscard]] const Eigen::Isometry3d& base_pose() const { return base_pose_; }
  // Joint values and velocities measured from the bodies, in q order.
  [[nodiscard]] Eigen::VectorXd q() const;
  [[nodiscard]] Eigen::VectorXd qdot() const;
  // The torques applied in the current step (after the effort limits), in q order.
  [[nodiscard]] const Eigen::VectorXd& torques() const { return tau_; }
  [[nodiscard]] const Eigen::VectorXd& rest_q() const { return rest_q_; }
  void set_rest_q(const Eigen::VectorXd& q) { rest_q_ = q; }
  // The Cartesian impedance the arm applies (taken over from the gripper's commands).
  [[nodiscard]] const scene::ImpedanceSpec& impedance() const { return impedance_; }
  // World pose of every link from the bodies (for drawing).
  [[nodiscard]] std::vector<Eigen::Isometry3d> link_world_poses() const;

 private:
  struct Body {
    std::unique_ptr<world::SimBody> sim;
    int root_link = -1;
  };
  void build_bodies(const Eigen::VectorXd& q0);
  void control();  // computes and applies the joint torques of the coming step
  void measure(Eigen::VectorXd& q, Eigen::VectorXd& qd) const;
  [[nodiscard]] Eigen::Isometry3d link_world_pose(int link) const;

  world::World& world_;
  RobotModel model_;
  Eigen::Isometry3d base_pose_;
  Eigen::VectorXd rest_q_;
  ArmControlParams params_;
  int flange_link_ = -1;
  Eigen::Isometry3d hand_in_flange_;
  std::vector<Body> bodies_;
  std::vector<int> body_of_link_;
  std::vector<Eigen::Isometry3d> link_in_body_;
  std::vector<std::unique_ptr<btTypedConstraint>> constraints_;
  std::vector<btHingeConstraint*> hinge_of_q_;
  scene::ImpedanceSpec impedance_;
  Eigen::VectorXd tau_;
  int listener_ = -1;
  // The control step's working storage (sized once: a step allocates nothing).
  Eigen::VectorXd q_, qd_, values_, tau_g_, posture_;
  std::vector<Eigen::Isometry3d> poses_;
  Eigen::MatrixXd jac_, jac_buffer_, null_;
  Eigen::Matrix<double, 6, Eigen::Dynamic> jjt_inv_jac_;
};

// The hand frame of the built-in gripper in the frame of the flange it is mounted on: the palm's
// back face on the flange, the fingers along the flange's z (docs/robots.md).
Eigen::Isometry3d gripper_hand_in_flange(double pad_size_y_m, double palm_gap_m, double palm_depth_m);

}  // namespace tactus::robot
