#pragma once
// A robot as plain data: links (inertial, collision and visual geometry) joined by joints in a
// tree, as a URDF describes it, plus forward kinematics and link Jacobians on that tree. Nothing
// here knows Bullet or XML: engine/robot/urdf_loader fills it, the simulation and the CLI read it.
//
// Joint positions q: one value per movable joint (revolute, continuous, prismatic that is not a
// mimic), in `RobotModel::movable` order: depth-first from the base link, the joints leaving a
// link taken in name order. A mimic joint follows its leader: q_mimic = multiplier * q_leader +
// offset. Radians and metres.
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

namespace tactus::robot {

enum class GeometryType { kBox, kCylinder, kSphere, kMesh };

struct Geometry {
  GeometryType type = GeometryType::kBox;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // in the link frame
  Eigen::Vector3d box_size_m = Eigen::Vector3d::Zero();      // full edge lengths
  double radius_m = 0.0;                                     // cylinder (along its z), sphere
  double length_m = 0.0;                                     // cylinder
  std::string mesh_file;                                     // resolved, existing path
  Eigen::Vector3d mesh_scale = Eigen::Vector3d::Ones();
  Eigen::Vector4f rgba{0.6f, 0.6f, 0.65f, 1.0f};             // visuals: the material's colour
};

struct Inertial {
  double mass_kg = 0.0;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // centre of mass frame in the link frame
  Eigen::Matrix3d inertia_kg_m2 = Eigen::Matrix3d::Zero();   // about the COM, in the origin's axes
};

struct Link {
  std::string name;
  std::optional<Inertial> inertial;
  std::vector<Geometry> collisions;
  std::vector<Geometry> visuals;
  int parent_joint = -1;  // -1 for the base link
};

enum class JointType { kFixed, kRevolute, kContinuous, kPrismatic };

struct Mimic {
  int leader = -1;  // joint index
  double multiplier = 1.0;
  double offset = 0.0;
};

struct Joint {
  std::string name;
  JointType type = JointType::kFixed;
  int parent = -1;  // link indices
  int child = -1;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // child frame in the parent's at q = 0
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();           // unit, in the joint (child) frame
  double lower = 0.0;  // limits; continuous joints: -inf / +inf
  double upper = 0.0;
  double effort = 0.0;    // N m or N (0: not given)
  double velocity = 0.0;  // rad/s or m/s (0: not given)
  double damping = 0.0;   // N m s/rad or N s/m
  double friction = 0.0;  // N m or N
  std::optional<Mimic> mimic;
  int q_index = -1;  // position in q, -1 for fixed and mimic joints
  [[nodiscard]] bool moves() const { return type != JointType::kFixed; }
};

struct RobotModel {
  std::string name;
  std::string source;        // the file it came from (for messages)
  std::vector<Link> links;   // base link first, then depth-first (a parent before its children)
  std::vector<Joint> joints; // in the same depth-first order
  std::vector<int> movable;  // joint indices in q order

  [[nodiscard]] int dof() const { return static_cast<int>(movable.size()); }
  [[nodiscard]] int base_link() const { return 0; }
  [[nodiscard]] int link_index(const std::string& link_name) const;  // -1 when absent
  [[nodiscard]] int joint_index(const std::string& joint_name) const;
  [[nodiscard]] double total_mass_kg() const;
};

const char* joint_type_name(JointType type);
const char* geometry_type_name(GeometryType type);

// Every joint's value (movable ones from q, mimic ones from their leader, fixed ones 0).
// q.size() must equal dof() (InputError otherwise).
Eigen::VectorXd joint_values(const RobotModel& robot, const Eigen::VectorXd& q);

// Pose of every link in the base link's frame.
std::vector<Eigen::Isometry3d> link_poses(const RobotModel& robot, const Eigen::VectorXd& q);
Eigen::Isometry3d link_pose(const RobotModel& robot, const Eigen::VectorXd& q, int link);

// Geometric Jacobian (6 x dof; rows: linear velocity, then angular velocity, both in the base
// frame) of the point `point_in_link` fixed to `link`. Mimic joints add to their leader's column.
Eigen::MatrixXd link_jacobian(const RobotModel& robot, const std::vector<Eigen::Isometry3d>& poses,
                              int link, const Eigen::Vector3d& point_in_link = Eigen::Vector3d::Zero());

// Joint torques that hold the robot still against gravity (base frame `gravity`), from every
// link's inertial: tau = -sum_i J_com_i^T m_i g. Extra point masses (e.g. a tool at a link) in
// `extra`: (link, point in link, mass).
struct PointMass {
  int link = -1;
  Eigen::Vector3d point_in_link = Eigen::Vector3d::Zero();
  double mass_kg = 0.0;
};
Eigen::VectorXd gravity_torques(const RobotModel& robot, const std::vector<Eigen::Isometry3d>& poses,
                                const Eigen::Vector3d& gravity, const std::vector<PointMass>& extra = {});

// Allocation-free forms for control loops: the outputs keep their storage from call to call
// (sized on the first call), so a step allocates nothing.
void joint_values(const RobotModel& robot, const Eigen::VectorXd& q, Eigen::VectorXd& values);
void link_poses(const RobotModel& robot, const Eigen::VectorXd& q, Eigen::VectorXd& values,
                std::vector<Eigen::Isometry3d>& poses);
void link_jacobian(const RobotModel& robot, const std::vector<Eigen::Isometry3d>& poses, int link,
                   const Eigen::Vector3d& point_in_link, Eigen::MatrixXd& jac);
void gravity_torques(const RobotModel& robot, const std::vector<Eigen::Isometry3d>& poses,
                     const Eigen::Vector3d& gravity, Eigen::VectorXd& tau, Eigen::MatrixXd& jac_buffer);

}  // namespace tactus::robot
