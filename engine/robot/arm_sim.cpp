#include "engine/robot/arm_sim.hpp"

#include <BulletDynamics/ConstraintSolver/btFixedConstraint.h>
#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>

#include "algorithms/common/error.hpp"
#include "engine/robot/inverse_kinematics.hpp"
#include "engine/world/bullet_util.hpp"
#include "engine/world/world.hpp"

namespace tactus::robot {

namespace {

using world::to_bt;
using world::to_eigen;

constexpr double kPi = 3.14159265358979323846;
// Bullet's own filter groups (btBroadphaseProxy): the arm is a group of its own that meets only
// the static scenery.
constexpr int kArmGroup = 1 << 6;
constexpr int kStaticGroup = 2;

Eigen::Vector3d clamp_norm(const Eigen::Vector3d& v, double max_norm) {
  const double n = v.norm();
  return n > max_norm ? Eigen::Vector3d(v * (max_norm / n)) : v;
}

// A rotation taking z onto `axis` (the hinge turns about its frames' z).
Eigen::Matrix3d z_onto(const Eigen::Vector3d& axis) {
  return Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis).toRotationMatrix();
}

double volume(const Geometry& g) {
  switch (g.type) {
    case GeometryType::kBox: return g.box_size_m.prod();
    case GeometryType::kCylinder: return kPi * g.radius_m * g.radius_m * g.length_m;
    case GeometryType::kSphere: return 4.0 / 3.0 * kPi * std::pow(g.radius_m, 3);
    case GeometryType::kMesh: return 0.0;
  }
  return 0.0;
}

scene::ObjectPart to_part(const Geometry& g, const Eigen::Isometry3d& link_in_body, double mass,
                          const Eigen::Vector4f& rgba) {
  scene::ObjectPart p;
  p.pose = link_in_body * g.origin;
  p.mass_kg = mass;
  p.color = rgba.head<3>();
  switch (g.type) {
    case GeometryType::kBox:
      p.shape = scene::PartShape::kBox;
      p.half_extents_m = 0.5 * g.box_size_m;
      break;
    case GeometryType::kCylinder:
      // URDF cylinders run along z, Tactus parts along x.
      p.shape = scene::PartShape::kCylinder;
      p.radius_m = g.radius_m;
      p.length_m = g.length_m;
      p.pose = p.pose * Eigen::AngleAxisd(0.5 * kPi, Eigen::Vector3d::UnitY());
      break;
    case GeometryType::kSphere:
      p.shape = scene::PartShape::kSphere;
      p.radius_m = g.radius_m;
      break;
    case GeometryType::kMesh:
      break;
  }
  return p;
}

}  // namespace

Eigen::Isometry3d gripper_hand_in_flange(double pad_size_y_m, double palm_gap_m, double palm_depth_m) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(0, 0, 0.5 * pad_size_y_m + palm_gap_m + palm_depth_m);
  // hand x = flange y, hand y (towards the fingertips) = flange z, hand z (closing) = flange x.
  t.linear() << 0, 0, 1, 1, 0, 0, 0, 1, 0;
  return t;
}

ArmSim::ArmSim(world::World& world, RobotModel model, const Eigen::Isometry3d& base_pose, const Eigen::VectorXd& rest_q,
               const std::string& flange_link, const ArmControlParams& params)
    : world_(world), model_(std::move(model)), base_pose_(base_pose), rest_q_(rest_q), params_(params) {
  flange_link_ = model_.link_index(flange_link);
  if (flange_link_ < 0) {
    throw InputError(model_.source + ": no link '" + flange_link + "' to mount the gripper on");
  }
  if (rest_q_.size() != model_.dof()) {
    throw InputError(model_.source + ": rest posture has " + std::to_string(rest_q_.size()) + " values, the arm " +
                     std::to_string(model_.dof()) + " movable joints");
  }
  for (const Joint& j : model_.joints) {
    if (j.type == JointType::kPrismatic) {
      throw InputError(model_.source + ": <joint name=\"" + j.name +
                       "\">: prismatic joints are not simulated in an arm yet; allowed: fixed, revolute, continuous");
    }
  }
  const auto& gp = world_.gripper().params();
  hand_in_flange_ = gripper_hand_in_flange(gp.pad_size_y_m, gp.palm_gap_m, gp.palm_size_m.y());

  // Posture: the flange where the gripper hangs, the rest posture's elbow.
  const Eigen::Isometry3d hand = world_.gripper().hand_pose();
  const IkResult ik = solve_ik(model_, flange_link_, hand_in_flange_, base_pose_.inverse() * hand, rest_q_);
  if (!ik.converged && (ik.position_error_m > 1e-4 || ik.angle_error_rad > 1e-3)) {
    throw InputError(model_.source + ": the arm cannot reach the scene's gripper pose from its base (" +
                     std::to_string(1000.0 * ik.position_error_m) + " mm, " +
                     std::to_string(ik.angle_error_rad * 180.0 / kPi) +
                     " deg off); move [robot] base_position_m or [gripper] position_m");
  }
  build_bodies(ik.q);

  // The palm welded to the flange where it is now.
  world::SimBody& palm = world_.gripper().palm();
  Body& flange_body = bodies_[static_cast<std::size_t>(body_of_link_[static_cast<std::size_t>(flange_link_)])];
  const btTransform weld = palm.body->getWorldTransform();
  auto fixed = std::make_unique<btFixedConstraint>(*flange_body.sim->body, *palm.body,
                                                   flange_body.sim->body->getWorldTransform().inverse() * weld,
                                                   btTransform::getIdentity());
  world_.dynamics().addConstraint(fixed.get(), true);
  constraints_.push_back(std::move(fixed));

  impedance_ = world_.gripper().impedance();
  tau_ = Eigen::VectorXd::Zero(model_.dof());
  control();
  listener_ = world_.add_step_listener([this](world::World&) { control(); });
}

ArmSim::~ArmSim() {
  world_.remove_step_listener(listener_);
  world_.gripper().set_impedance(impedance_);  // the gripper floats on its own again
  for (auto& c : constraints_) world_.dynamics().removeConstraint(c.get());
  for (auto& b : bodies_) world_.dynamics().removeRigidBody(b.sim->body.get());
}

void ArmSim::build_bodies(const Eigen::VectorXd& q0) {
  const std::vector<Eigen::Isometry3d> poses = link_poses(model_, q0);
  body_of_link_.assign(model_.links.size(), -1);
  link_in_body_.assign(model_.links.size(), Eigen::Isometry3d::Identity());
  // Links joined by fixed joints share their parent's body.
  for (std::size_t i = 0; i < model_.links.size(); ++i) {
    const int pj = model_.links[i].parent_joint;
    if (pj >= 0 && !model_.joints[static_cast<std::size_t>(pj)].moves()) {
      const Joint& j = model_.joints[static_cast<std::size_t>(pj)];
      body_of_link_[i] = body_of_link_[static_cast<std::size_t>(j.parent)];
      link_in_body_[i] = link_in_body_[static_cast<std::size_t>(j.parent)] * j.origin;
    } else {
      body_of_link_[i] = static_cast<int>(bodies_.size());
      bodies_.push_back(Body{nullptr, static_cast<int>(i)});
    }
  }
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    std::vector<scene::ObjectPart> parts;
    double unplaced_mass = 0.0;
    for (std::size_t i = 0; i < model_.links.size(); ++i) {
      if (body_of_link_[i] != static_cast<int>(b)) continue;
      const Link& l = model_.links[i];
      const double mass = l.inertial ? l.inertial->mass_kg : 0.0;
      double total_volume = 0.0;
      for (const Geometry& g : l.collisions) {
        if (g.type == GeometryType::kMesh) {
          throw InputError(model_.source + ": <link name=\"" + l.name +
                           "\"> <collision>: mesh collisions are not simulated in an arm yet; allowed: box, "
                           "cylinder, sphere");
        }
        total_volume += volume(g);
      }
      if (total_volume <= 0.0) {
        unplaced_mass += mass;
        continue;
      }
      const Eigen::Vector4f rgba = l.visuals.empty() ? Eigen::Vector4f(0.6f, 0.6f, 0.65f, 1.0f) : l.visuals[0].rgba;
      for (const Geometry& g : l.collisions) {
        parts.push_back(to_part(g, link_in_body_[i], mass * volume(g) / total_volume, rgba));
      }
    }
    if (parts.empty() || unplaced_mass > 0.0) {
      // A link without collision geometry still has its mass: a small sphere at its origin.
      scene::ObjectPart p;
      p.shape = scene::PartShape::kSphere;
      p.radius_m = 0.01;
      p.mass_kg = std::max(unplaced_mass, parts.empty() ? 0.05 : 0.0);
      parts.push_back(p);
    }
    const int root = bodies_[b].root_link;
    const bool is_base = root == model_.base_link();
    auto sim = world::make_body(model_.links[static_cast<std::size_t>(root)].name,
                                is_base ? world::BodyKind::kStatic : world::BodyKind::kPalm, std::move(parts),
                                base_pose_ * poses[static_cast<std::size_t>(root)], 0.5);
    world_.dynamics().addRigidBody(sim->body.get(), kArmGroup, kStaticGroup);
    bodies_[b].sim = std::move(sim);
  }
  hinge_of_q_.assign(static_cast<std::size_t>(model_.dof()), nullptr);
  for (std::size_t ji = 0; ji < model_.joints.size(); ++ji) {
    const Joint& j = model_.joints[ji];
    if (!j.moves()) continue;
    Body& parent = bodies_[static_cast<std::size_t>(body_of_link_[static_cast<std::size_t>(j.parent)])];
    Body& child = bodies_[static_cast<std::size_t>(body_of_link_[static_cast<std::size_t>(j.child)])];
    Eigen::Isometry3d axis_frame = Eigen::Isometry3d::Identity();
    axis_frame.linear() = z_onto(j.axis);
    // Frame B is the joint frame carried by the child: it meets frame A (carried by the parent)
    // at q = 0, so the hinge angle is the joint value (the child's frame is the joint frame).
    const Eigen::Isometry3d in_parent = parent.sim->frame_in_com * link_in_body_[static_cast<std::size_t>(j.parent)] *
                                        j.origin * axis_frame;
    const Eigen::Isometry3d in_child = child.sim->frame_in_com * axis_frame;
    // useReferenceFrameA: the hinge angle is then the child's turn relative to the parent about
    // +axis, the URDF's sign, so the limits carry over unchanged.
    auto hinge = std::make_unique<btHingeConstraint>(*parent.sim->body, *child.sim->body, to_bt(in_parent),
                                                     to_bt(in_child), true);
    if (j.type == JointType::kRevolute) hinge->setLimit(j.lower, j.upper, 0.9, 0.3, 1.0);
    if (params_.joint_solver_iterations > 0) hinge->setOverrideNumSolverIterations(params_.joint_solver_iterations);
    world_.dynamics().addConstraint(hinge.get(), true);
    if (j.q_index >= 0) hinge_of_q_[static_cast<std::size_t>(j.q_index)] = hinge.get();
    constraints_.push_back(std::move(hinge));
  }
}

Eigen::Isometry3d ArmSim::link_world_pose(int link) const {
  const Body& b = bodies_[static_cast<std::size_t>(body_of_link_[static_cast<std::size_t>(link)])];
  return b.sim->frame_pose() * link_in_body_[static_cast<std::size_t>(link)];
}

std::vector<Eigen::Isometry3d> ArmSim::link_world_poses() const {
  std::vector<Eigen::Isometry3d> out;
  for (std::size_t i = 0; i < model_.links.size(); ++i) out.push_back(link_world_pose(static_cast<int>(i)));
  return out;
}

void ArmSim::measure(Eigen::VectorXd& q, Eigen::VectorXd& qd) const {
  q.resize(model_.dof());
  qd.resize(model_.dof());
  for (int i = 0; i < model_.dof(); ++i) {
    const Joint& j = model_.joints[static_cast<std::size_t>(model_.movable[static_cast<std::size_t>(i)])];
    const Eigen::Isometry3d joint_frame = link_world_pose(j.parent) * j.origin;
    const Eigen::Quaterniond rel(joint_frame.linear().transpose() * link_world_pose(j.child).linear());
    double angle = 2.0 * std::atan2(rel.vec().dot(j.axis), rel.w());
    if (angle > kPi) angle -= 2 * kPi;
    if (angle < -kPi) angle += 2 * kPi;
    q[i] = angle;
    const Eigen::Vector3d axis = joint_frame.linear() * j.axis;
    const auto& parent = bodies_[static_cast<std::size_t>(body_of_link_[static_cast<std::size_t>(j.parent)])].sim;
    const auto& child = bodies_[static_cast<std::size_t>(body_of_link_[static_cast<std::size_t>(j.child)])].sim;
    qd[i] = (child->angular_velocity() - parent->angular_velocity()).dot(axis);
  }
}

Eigen::VectorXd ArmSim::q() const {
  Eigen::VectorXd q, qd;
  measure(q, qd);
  return q;
}

Eigen::VectorXd ArmSim::qdot() const {
  Eigen::VectorXd q, qd;
  measure(q, qd);
  return qd;
}

void ArmSim::control() {
  world::Gripper& gripper = world_.gripper();
  // Take over the Cartesian impedance a task commands on the gripper (its palm force then is 0).
  const scene::ImpedanceSpec commanded = gripper.impedance();
  if (commanded.stiffness_n_per_m != 0.0 || commanded.damping_ns_per_m != 0.0 ||
      commanded.rot_stiffness_nm_per_rad != 0.0 || commanded.rot_damping_nms_per_rad != 0.0) {
    impedance_ = commanded;
    gripper.set_impedance(scene::ImpedanceSpec{0.0, 0.0, 0.0, 0.0});
  }
  const int n = model_.dof();
  measure(q_, qd_);
  const Eigen::VectorXd& q = q_;
  const Eigen::VectorXd& qd = qd_;
  link_poses(model_, q, values_, poses_);
  const Eigen::Matrix3d base_r = base_pose_.linear();

  // Cartesian impedance at the hand frame origin, in the world, mapped by J^T (base frame).
  const Eigen::Isometry3d hand = gripper.hand_pose();
  const Eigen::Isometry3d& target = gripper.target();
  const Eigen::Vector3d w = gripper.palm().angular_velocity();
  const Eigen::Vector3d force =
      clamp_norm(impedance_.stiffness_n_per_m * (target.translation() - hand.translation()) -
                     impedance_.damping_ns_per_m * gripper.hand_linear_velocity(),
                 params_.max_force_n);
  const Eigen::AngleAxisd err(target.linear() * hand.linear().transpose());
  const Eigen::Vector3d moment = clamp_norm(
      impedance_.rot_stiffness_nm_per_rad * err.angle() * err.axis() - impedance_.rot_damping_nms_per_rad * w,
      params_.max_torque_nm);
  Eigen::Matrix<double, 6, 1> wrench;
  wrench << base_r.transpose() * force, base_r.transpose() * moment;
  link_jacobian(model_, poses_, flange_link_, hand_in_flange_.translation(), jac_);
  tau_.resize(n);
  Eigen::VectorXd& tau = tau_;
  tau.noalias() = jac_.transpose() * wrench;

  // Gravity of the links (the gripper's bodies carry none: World compensates them).
  gravity_torques(model_, poses_, base_r.transpose() * world_.gravity(), tau_g_, jac_buffer_);
  tau += tau_g_;

  // Rest posture in the null space of the end effector: N = I - J^T (J J^T)^-1 J.
  Eigen::Matrix<double, 6, 6> jjt;
  jjt.noalias() = jac_ * jac_.transpose();
  jjt.diagonal().array() += 1e-6;
  const Eigen::LDLT<Eigen::Matrix<double, 6, 6>> ldlt(jjt);
  jjt_inv_jac_.resize(6, n);
  jjt_inv_jac_ = jac_;
  ldlt.solveInPlace(jjt_inv_jac_);
  null_.resize(n, n);
  null_.noalias() = -jac_.transpose() * jjt_inv_jac_;
  null_.diagonal().array() += 1.0;
  posture_.resize(n);
  posture_ = params_.null_stiffness_nm_per_rad * (rest_q_ - q) - params_.null_damping_nms_per_rad * qd;
  tau.noalias() += null_ * posture_;

  for (int i = 0; i < n; ++i) {
    const Joint& j = model_.joints[static_cast<std::size_t>(model_.movable[static_cast<std::size_t>(i)])];
    tau[i] -= j.damping * qd[i];
    if (j.type == JointType::kRevolute) {
      const double lo = j.lower + params_.limit_margin_rad, hi = j.upper - params_.limit_margin_rad;
      if (q[i] < lo) tau[i] += params_.limit_stiffness_nm_per_rad * (lo - q[i]) - params_.limit_damping_nms_per_rad * qd[i];
      if (q[i] > hi) tau[i] += params_.limit_stiffness_nm_per_rad * (hi - q[i]) - params_.limit_damping_nms_per_rad * qd[i];
    }
    if (j.effort > 0.0) tau[i] = std::clamp(tau[i], -j.effort, j.effort);
  }

  for (int i = 0; i < n; ++i) {
    const Joint& j = model_.joints[static_cast<std::size_t>(model_.movable[static_cast<std::size_t>(i)])];
    const Eigen::Vector3d axis = (link_world_pose(j.parent) * j.origin).linear() * j.axis;
    const btVector3 t = to_bt(Eigen::Vector3d(tau[i] * axis));
    bodies_[static_cast<std::size_t>(body_of_link_[static_cast<std::size_t>(j.child)])].sim->body->applyTorque(t);
    bodies_[static_cast<std::size_t>(body_of_link_[static_cast<std::size_t>(j.parent)])].sim->body->applyTorque(-t);
  }
}

}  // namespace tactus::robot
