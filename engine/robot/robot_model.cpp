#include "engine/robot/robot_model.hpp"

#include <string>

#include "algorithms/common/error.hpp"

namespace tactus::robot {

int RobotModel::link_index(const std::string& link_name) const {
  for (std::size_t i = 0; i < links.size(); ++i) {
    if (links[i].name == link_name) return static_cast<int>(i);
  }
  return -1;
}

int RobotModel::joint_index(const std::string& joint_name) const {
  for (std::size_t i = 0; i < joints.size(); ++i) {
    if (joints[i].name == joint_name) return static_cast<int>(i);
  }
  return -1;
}

double RobotModel::total_mass_kg() const {
  double m = 0.0;
  for (const Link& l : links) {
    if (l.inertial) m += l.inertial->mass_kg;
  }
  return m;
}

const char* joint_type_name(JointType type) {
  switch (type) {
    case JointType::kFixed: return "fixed";
    case JointType::kRevolute: return "revolute";
    case JointType::kContinuous: return "continuous";
    case JointType::kPrismatic: return "prismatic";
  }
  return "?";
}

const char* geometry_type_name(GeometryType type) {
  switch (type) {
    case GeometryType::kBox: return "box";
    case GeometryType::kCylinder: return "cylinder";
    case GeometryType::kSphere: return "sphere";
    case GeometryType::kMesh: return "mesh";
  }
  return "?";
}

void joint_values(const RobotModel& robot, const Eigen::VectorXd& q, Eigen::VectorXd& v) {
  if (q.size() != robot.dof()) {
    throw InputError(robot.source + ": " + std::to_string(q.size()) + " joint values given, the robot has " +
                     std::to_string(robot.dof()) + " movable joints");
  }
  v.resize(static_cast<Eigen::Index>(robot.joints.size()));
  v.setZero();
  for (std::size_t j = 0; j < robot.joints.size(); ++j) {
    const Joint& joint = robot.joints[j];
    if (joint.q_index >= 0) v[static_cast<Eigen::Index>(j)] = q[joint.q_index];
  }
  // Leaders are never mimics themselves (the loader checks), so one pass suffices.
  for (std::size_t j = 0; j < robot.joints.size(); ++j) {
    const Joint& joint = robot.joints[j];
    if (joint.mimic) {
      v[static_cast<Eigen::Index>(j)] = joint.mimic->multiplier * v[joint.mimic->leader] + joint.mimic->offset;
    }
  }
}

Eigen::VectorXd joint_values(const RobotModel& robot, const Eigen::VectorXd& q) {
  Eigen::VectorXd v;
  joint_values(robot, q, v);
  return v;
}

namespace {

Eigen::Isometry3d joint_motion(const Joint& joint, double value) {
  Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
  switch (joint.type) {
    case JointType::kRevolute:
    case JointType::kContinuous:
      m.linear() = Eigen::AngleAxisd(value, joint.axis).toRotationMatrix();
      break;
    case JointType::kPrismatic:
      m.translation() = value * joint.axis;
      break;
    case JointType::kFixed:
      break;
  }
  return m;
}

}  // namespace

void link_poses(const RobotModel& robot, const Eigen::VectorXd& q, Eigen::VectorXd& values,
                std::vector<Eigen::Isometry3d>& poses) {
  joint_values(robot, q, values);
  poses.resize(robot.links.size());
  poses[0] = Eigen::Isometry3d::Identity();
  // Joints are stored parent-first, so each parent pose is known when its child is reached.
  for (std::size_t j = 0; j < robot.joints.size(); ++j) {
    const Joint& joint = robot.joints[j];
    poses[static_cast<std::size_t>(joint.child)] =
        poses[static_cast<std::size_t>(joint.parent)] * joint.origin *
        joint_motion(joint, values[static_cast<Eigen::Index>(j)]);
  }
}

std::vector<Eigen::Isometry3d> link_poses(const RobotModel& robot, const Eigen::VectorXd& q) {
  Eigen::VectorXd values;
  std::vector<Eigen::Isometry3d> poses;
  link_poses(robot, q, values, poses);
  return poses;
}

Eigen::Isometry3d link_pose(const RobotModel& robot, const Eigen::VectorXd& q, int link) {
  return link_poses(robot, q).at(static_cast<std::size_t>(link));
}

void link_jacobian(const RobotModel& robot, const std::vector<Eigen::Isometry3d>& poses, int link,
                   const Eigen::Vector3d& point_in_link, Eigen::MatrixXd& jac) {
  jac.resize(6, robot.dof());
  jac.setZero();
  const Eigen::Vector3d p = poses[static_cast<std::size_t>(link)] * point_in_link;
  for (int j = robot.links[static_cast<std::size_t>(link)].parent_joint; j >= 0;
       j = robot.links[static_cast<std::size_t>(robot.joints[static_cast<std::size_t>(j)].parent)].parent_joint) {
    const Joint& joint = robot.joints[static_cast<std::size_t>(j)];
    if (!joint.moves()) continue;
    int column = joint.q_index;
    double scale = 1.0;
    if (joint.mimic) {
      column = robot.joints[static_cast<std::size_t>(joint.mimic->leader)].q_index;
      scale = joint.mimic->multiplier;
    }
    // The child link's frame is the joint frame, and the axis does not move with the joint.
    const Eigen::Isometry3d& frame = poses[static_cast<std::size_t>(joint.child)];
    const Eigen::Vector3d axis = frame.linear() * joint.axis;
    if (joint.type == JointType::kPrismatic) {
      jac.block<3, 1>(0, column) += scale * axis;
    } else {
      jac.block<3, 1>(0, column) += scale * axis.cross(p - frame.translation());
      jac.block<3, 1>(3, column) += scale * axis;
    }
  }
}

Eigen::MatrixXd link_jacobian(const RobotModel& robot, const std::vector<Eigen::Isometry3d>& poses, int link,
                              const Eigen::Vector3d& point_in_link) {
  Eigen::MatrixXd jac;
  link_jacobian(robot, poses, link, point_in_link, jac);
  return jac;
}

void gravity_torques(const RobotModel& robot, const std::vector<Eigen::Isometry3d>& poses,
                     const Eigen::Vector3d& gravity, Eigen::VectorXd& tau, Eigen::MatrixXd& jac) {
  tau.resize(robot.dof());
  tau.setZero();
  for (std::size_t i = 0; i < robot.links.size(); ++i) {
    const Link& l = robot.links[i];
    if (!l.inertial || l.inertial->mass_kg <= 0.0) continue;
    link_jacobian(robot, poses, static_cast<int>(i), l.inertial->origin.translation(), jac);
    tau.noalias() -= jac.topRows<3>().transpose() * (l.inertial->mass_kg * gravity);
  }
}

Eigen::VectorXd gravity_torques(const RobotModel& robot, const std::vector<Eigen::Isometry3d>& poses,
                                const Eigen::Vector3d& gravity, const std::vector<PointMass>& extra) {
  Eigen::VectorXd tau = Eigen::VectorXd::Zero(robot.dof());
  for (std::size_t i = 0; i < robot.links.size(); ++i) {
    const Link& l = robot.links[i];
    if (!l.inertial || l.inertial->mass_kg <= 0.0) continue;
    const Eigen::MatrixXd jac = link_jacobian(robot, poses, static_cast<int>(i), l.inertial->origin.translation());
    tau -= jac.topRows<3>().transpose() * (l.inertial->mass_kg * gravity);
  }
  for (const PointMass& m : extra) {
    const Eigen::MatrixXd jac = link_jacobian(robot, poses, m.link, m.point_in_link);
    tau -= jac.topRows<3>().transpose() * (m.mass_kg * gravity);
  }
  return tau;
}

}  // namespace tactus::robot
