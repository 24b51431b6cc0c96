// The URDF robots: the shipped arm's forward kinematics against a Denavit-Hartenberg product of
// the published KUKA LWR 4 joint layout (written here, independent of the URDF's tree), the link
// Jacobian and the gravity torques against finite differences of the kinematics and of the
// potential energy, the gripper's mimic coupling, and the loader's refusals of malformed files.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "algorithms/common/error.hpp"
#include "engine/gripper/gripper.hpp"
#include "engine/robot/pad_frames.hpp"
#include "engine/robot/robot_model.hpp"
#include "engine/robot/urdf_loader.hpp"

namespace tactus::robot {
namespace {

namespace fs = std::filesystem;

const fs::path kRobots = fs::path(TACTUS_TEST_DATA_DIR).parent_path().parent_path() / "assets" / "robots";
constexpr double kPi = 3.14159265358979323846;

// Standard DH: T_i = Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i), the LWR 4's published table
// (a = 0 throughout; d = 0.31, 0, 0.40, 0, 0.39, 0, 0.078 m; alpha = +-pi/2 alternating).
Eigen::Isometry3d dh_flange(const Eigen::VectorXd& q) {
  const double d[7] = {0.31, 0.0, 0.40, 0.0, 0.39, 0.0, 0.078};
  const double alpha[7] = {kPi / 2, -kPi / 2, -kPi / 2, kPi / 2, kPi / 2, -kPi / 2, 0.0};
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 7; ++i) {
    Eigen::Isometry3d step = Eigen::Isometry3d::Identity();
    step.rotate(Eigen::AngleAxisd(q[i], Eigen::Vector3d::UnitZ()));
    step.translate(Eigen::Vector3d(0, 0, d[i]));
    step.rotate(Eigen::AngleAxisd(alpha[i], Eigen::Vector3d::UnitX()));
    t = t * step;
  }
  return t;
}

TEST(ArmKinematics, FlangeMatchesTheDenavitHartenbergProduct) {
  const RobotModel arm = load_urdf(kRobots / "lwr4_arm.urdf");
  ASSERT_EQ(arm.dof(), 7);
  const int flange = arm.link_index("flange");
  ASSERT_GE(flange, 0);
  std::mt19937_64 rng(17);
  std::vector<Eigen::VectorXd> qs;
  qs.push_back(Eigen::VectorXd::Zero(7));
  Eigen::VectorXd elbow(7);
  elbow << 0.0, 0.5, 0.0, -1.2, 0.0, 0.8, 0.0;
  qs.push_back(elbow);
  for (int k = 0; k < 20; ++k) {
    Eigen::VectorXd q(7);
    for (int i = 0; i < 7; ++i) {
      const Joint& j = arm.joints[static_cast<std::size_t>(arm.movable[static_cast<std::size_t>(i)])];
      q[i] = std::uniform_real_distribution<double>(j.lower, j.upper)(rng);
    }
    qs.push_back(q);
  }
  for (const Eigen::VectorXd& q : qs) {
    const Eigen::Isometry3d urdf = link_pose(arm, q, flange);
    const Eigen::Isometry3d dh = dh_flange(q);
    EXPECT_LT((urdf.translation() - dh.translation()).norm(), 1e-12) << q.transpose();
    EXPECT_LT((urdf.linear() - dh.linear()).norm(), 1e-12) << q.transpose();
  }
  // Standing straight: the flange 0.31 + 0.40 + 0.39 + 0.078 m above the base.
  EXPECT_NEAR(link_pose(arm, qs[0], flange).translation().z(), 1.178, 1e-12);
}

TEST(ArmKinematics, LimitsAreThePublishedOnes) {
  const RobotModel arm = load_urdf(kRobots / "lwr4_arm.urdf");
  const double limit_deg[7] = {170, 120, 170, 120, 170, 120, 170};
  for (int i = 0; i < 7; ++i) {
    const Joint& j = arm.joints[static_cast<std::size_t>(arm.movable[static_cast<std::size_t>(i)])];
    EXPECT_EQ(j.name, "a" + std::to_string(i + 1));
    EXPECT_EQ(j.type, JointType::kRevolute);
    EXPECT_NEAR(j.upper, limit_deg[i] * kPi / 180, 1e-5);
    EXPECT_NEAR(j.lower, -limit_deg[i] * kPi / 180, 1e-5);
  }
}

Eigen::Vector3d rotation_log(const Eigen::Matrix3d& r) {
  const Eigen::AngleAxisd aa(r);
  return aa.angle() * aa.axis();
}

TEST(ArmKinematics, JacobianMatchesFiniteDifferences) {
  const RobotModel arm = load_urdf(kRobots / "lwr4_arm.urdf");
  const int link = arm.link_index("link_6");
  const Eigen::Vector3d point(0.02, -0.01, 0.07);
  Eigen::VectorXd q(7);
  q << 0.3, -0.7, 1.1, 1.4, -0.5, 0.9, 2.0;
  const auto poses = link_poses(arm, q);
  const Eigen::MatrixXd jac = link_jacobian(arm, poses, link, point);
  const double h = 1e-6;
  for (int i = 0; i < 7; ++i) {
    Eigen::VectorXd qp = q, qm = q;
    qp[i] += h;
    qm[i] -= h;
    const Eigen::Isometry3d tp = link_pose(arm, qp, link), tm = link_pose(arm, qm, link);
    const Eigen::Vector3d v = (tp * point - tm * point) / (2 * h);
    const Eigen::Vector3d w = rotation_log(tp.linear() * tm.linear().transpose()) / (2 * h);
    EXPECT_LT((jac.block<3, 1>(0, i) - v).norm(), 1e-7) << "joint " << i;
    EXPECT_LT((jac.block<3, 1>(3, i) - w).norm(), 1e-7) << "joint " << i;
  }
  // Joint 7 does not move link 6.
  EXPECT_EQ(jac.col(6).norm(), 0.0);
}

TEST(ArmKinematics, GravityTorquesAreTheGradientOfThePotentialEnergy) {
  const RobotModel arm = load_urdf(kRobots / "lwr4_arm.urdf");
  const Eigen::Vector3d g(0, 0, -9.81);
  const PointMass tool{arm.link_index("flange"), Eigen::Vector3d(0, 0, 0.2), 1.5};
  auto energy = [&](const Eigen::VectorXd& q) {
    const auto poses = link_poses(arm, q);
    double v = 0;
    for (std::size_t i = 0; i < arm.links.size(); ++i) {
      if (!arm.links[i].inertial) continue;
      v -= arm.links[i].inertial->mass_kg * g.dot(poses[i] * arm.links[i].inertial->origin.translation());
    }
    v -= tool.mass_kg * g.dot(poses[static_cast<std::size_t>(tool.link)] * tool.point_in_link);
    return v;
  };
  Eigen::VectorXd q(7);
  q << -0.4, 0.6, 0.2, -1.0, 0.7, 0.5, -0.3;
  const Eigen::VectorXd tau = gravity_torques(arm, link_poses(arm, q), g, {tool});
  const double h = 1e-6;
  for (int i = 0; i < 7; ++i) {
    Eigen::VectorXd qp = q, qm = q;
    qp[i] += h;
    qm[i] -= h;
    EXPECT_NEAR(tau[i], (energy(qp) - energy(qm)) / (2 * h), 1e-6) << "joint " << i;
  }
  // The vertical first axis carries no gravity torque; the shoulder carries the most.
  EXPECT_NEAR(tau[0], 0.0, 1e-9);
  EXPECT_GT(std::abs(tau[1]), 10.0);
}

TEST(GripperUrdf, MimicJawFollowsItsLeader) {
  const RobotModel g = load_urdf(kRobots / "thesis_gripper.urdf");
  ASSERT_EQ(g.dof(), 1);
  const Joint& follower = g.joints[static_cast<std::size_t>(g.joint_index("jaw_1_joint"))];
  ASSERT_TRUE(follower.mimic.has_value());
  EXPECT_EQ(g.joints[static_cast<std::size_t>(follower.mimic->leader)].name, "jaw_0_joint");
  EXPECT_EQ(follower.q_index, -1);
  const std::vector<int> pads = pad_frame_links(g);
  ASSERT_EQ(pads.size(), 2u);
  for (double half : {0.0, 0.025, 0.06}) {
    const auto poses = link_poses(g, Eigen::VectorXd::Constant(1, half));
    const Eigen::Isometry3d hand = poses[static_cast<std::size_t>(g.link_index("hand"))];
    const Eigen::Vector3d p0 = hand.inverse() * poses[static_cast<std::size_t>(pads[0])].translation();
    const Eigen::Vector3d p1 = hand.inverse() * poses[static_cast<std::size_t>(pads[1])].translation();
    // Symmetric about the grasp centre along the closing axis (hand z), 1 cm apart along hand x.
    EXPECT_NEAR(p0.z(), -half, 1e-12);
    EXPECT_NEAR(p1.z(), half, 1e-12);
    EXPECT_NEAR(p1.x() - p0.x(), 0.010, 1e-12);
    EXPECT_NEAR(p0.y(), 0.0, 1e-12);
  }
  // The mimic jaw's Jacobian column is the leader's, mirrored: opening moves the pads apart.
  const auto poses = link_poses(g, Eigen::VectorXd::Constant(1, 0.03));
  const Eigen::MatrixXd j0 = link_jacobian(g, poses, pads[0]);
  const Eigen::MatrixXd j1 = link_jacobian(g, poses, pads[1]);
  EXPECT_LT((j0.topRows<3>() + j1.topRows<3>()).norm(), 1e-12);
  EXPECT_NEAR(j0.topRows<3>().norm(), 1.0, 1e-12);
}

TEST(GripperUrdf, ThesisGripperHasTheBuiltInGrippersDimensions) {
  const RobotModel g = load_urdf(kRobots / "thesis_gripper.urdf");
  const world::GripperParams p;
  const Link& palm = g.links[static_cast<std::size_t>(g.link_index("palm"))];
  ASSERT_TRUE(palm.inertial.has_value());
  EXPECT_DOUBLE_EQ(palm.inertial->mass_kg, p.palm_mass_kg);
  ASSERT_EQ(palm.collisions.size(), 1u);
  // Palm box in the mount frame: x = hand z, y = hand x, z = hand y.
  EXPECT_NEAR(palm.collisions[0].box_size_m.x(), p.palm_size_m.z(), 1e-9);
  EXPECT_NEAR(palm.collisions[0].box_size_m.y(), p.palm_size_m.x(), 1e-9);
  EXPECT_NEAR(palm.collisions[0].box_size_m.z(), p.palm_size_m.y(), 1e-9);
  for (const char* jaw : {"jaw_0", "jaw_1"}) {
    const Link& l = g.links[static_cast<std::size_t>(g.link_index(jaw))];
    EXPECT_DOUBLE_EQ(l.inertial->mass_kg, p.jaw_mass_kg);
    ASSERT_EQ(l.collisions.size(), 2u);
    EXPECT_NEAR(l.collisions[0].box_size_m.x(), p.pad_size_x_m, 1e-9);
    EXPECT_NEAR(l.collisions[0].box_size_m.y(), p.pad_size_y_m, 1e-9);
    EXPECT_NEAR(l.collisions[0].box_size_m.z(), p.foam_thickness_m, 1e-9);
    EXPECT_NEAR(l.collisions[1].box_size_m.z(), p.backing_thickness_m, 1e-9);
  }
  const Joint& jaw0 = g.joints[static_cast<std::size_t>(g.joint_index("jaw_0_joint"))];
  EXPECT_NEAR(jaw0.upper, 0.5 * p.max_opening_m, 1e-9);
  EXPECT_NEAR(jaw0.lower, -p.foam_thickness_m, 1e-9);
  // Grasp centre to the palm's back face: half a pad, the finger gap, the palm's depth.
  const auto poses = link_poses(g, Eigen::VectorXd::Zero(1));
  EXPECT_NEAR(poses[static_cast<std::size_t>(g.link_index("hand"))].translation().z(),
              0.5 * p.pad_size_y_m + p.palm_gap_m + p.palm_size_m.y(), 1e-9);
}

TEST(GripperUrdf, NarrowGripperIsAnotherShape) {
  const RobotModel n = load_urdf(kRobots / "narrow_gripper.urdf");
  const RobotModel t = load_urdf(kRobots / "thesis_gripper.urdf");
  EXPECT_EQ(n.dof(), 1);
  EXPECT_EQ(pad_frame_links(n).size(), 2u);
  const auto pad_area = [](const RobotModel& r) {
    const Link& l = r.links[static_cast<std::size_t>(r.link_index("jaw_0"))];
    return l.collisions[0].box_size_m.x() * l.collisions[0].box_size_m.y();
  };
  EXPECT_LT(pad_area(n), 0.1 * pad_area(t));
  EXPECT_LT(n.total_mass_kg(), 0.5 * t.total_mass_kg());
}

// ------------------------------------------------------------------ malformed files

class MalformedUrdf : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("tactus_urdf_test_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  // Writes a robot of a base link and one child joined by `joint_xml`, plus `extra`.
  fs::path write(const std::string& name, const std::string& body) {
    const fs::path p = dir_ / name;
    std::ofstream(p) << "<?xml version=\"1.0\"?>\n<robot name=\"r\">\n" << body << "</robot>\n";
    return p;
  }
  std::string error_of(const fs::path& p) {
    try {
      (void)load_urdf(p);
    } catch (const InputError& e) {
      return e.what();
    }
    ADD_FAILURE() << p << " was accepted";
    return "";
  }
  fs::path dir_;
};

const std::string kTwoLinks = "<link name=\"base\"/>\n<link name=\"arm\"/>\n";

TEST_F(MalformedUrdf, MissingParentLink) {
  const std::string e = error_of(write("no_parent.urdf", kTwoLinks +
      "<joint name=\"j\" type=\"fixed\"><parent link=\"nowhere\"/><child link=\"arm\"/></joint>\n"));
  EXPECT_NE(e.find("no_parent.urdf"), std::string::npos) << e;
  EXPECT_NE(e.find("nowhere"), std::string::npos) << e;
  EXPECT_NE(e.find("not a valid URDF"), std::string::npos) << e;
}

TEST_F(MalformedUrdf, UnknownJointType) {
  const std::string e = error_of(write("ball.urdf", kTwoLinks +
      "<joint name=\"j\" type=\"ball\"><parent link=\"base\"/><child link=\"arm\"/></joint>\n"));
  EXPECT_NE(e.find("ball.urdf"), std::string::npos) << e;
  EXPECT_NE(e.find("[ball]"), std::string::npos) << e;
  EXPECT_NE(e.find("fixed, revolute, continuous or prismatic"), std::string::npos) << e;
}

TEST_F(MalformedUrdf, FloatingJointIsRefusedByTactus) {
  const std::string e = error_of(write("floating.urdf", kTwoLinks +
      "<joint name=\"free\" type=\"floating\"><parent link=\"base\"/><child link=\"arm\"/></joint>\n"));
  EXPECT_NE(e.find("<joint name=\"free\"> type: floating joints are not supported; allowed: fixed, revolute, "
                   "continuous, prismatic"),
            std::string::npos)
      << e;
}

TEST_F(MalformedUrdf, NegativeMass) {
  const std::string e = error_of(write("negative_mass.urdf",
      "<link name=\"base\"><inertial><mass value=\"-1.5\"/><inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" "
      "izz=\"1\"/></inertial></link>\n"));
  EXPECT_NE(e.find("negative_mass.urdf: <link name=\"base\"> <inertial><mass value>: -1.5"), std::string::npos) << e;
  EXPECT_NE(e.find("allowed: a finite mass >= 0"), std::string::npos) << e;
}

TEST_F(MalformedUrdf, MeshFileAbsent) {
  const std::string e = error_of(write("mesh.urdf",
      "<link name=\"base\"><visual><geometry><mesh filename=\"meshes/missing.stl\"/></geometry></visual></link>\n"));
  EXPECT_NE(e.find("<link name=\"base\"> <visual> #1 <mesh filename>"), std::string::npos) << e;
  EXPECT_NE(e.find("'meshes/missing.stl' not found"), std::string::npos) << e;
  // The same file, present: accepted, and the path resolved against the URDF's folder.
  fs::create_directories(dir_ / "meshes");
  std::ofstream(dir_ / "meshes" / "missing.stl") << "solid s\nendsolid s\n";
  const RobotModel r = load_urdf(dir_ / "mesh.urdf");
  ASSERT_EQ(r.links[0].visuals.size(), 1u);
  EXPECT_EQ(fs::path(r.links[0].visuals[0].mesh_file), dir_ / "meshes" / "missing.stl");
}

TEST_F(MalformedUrdf, InvertedLimitsAndBadMimic) {
  std::string e = error_of(write("limits.urdf", kTwoLinks +
      "<joint name=\"j\" type=\"prismatic\"><parent link=\"base\"/><child link=\"arm\"/>"
      "<limit lower=\"0.2\" upper=\"0.1\" effort=\"1\" velocity=\"1\"/></joint>\n"));
  EXPECT_NE(e.find("<joint name=\"j\"> <limit>: lower 0.2"), std::string::npos) << e;
  e = error_of(write("mimic.urdf", kTwoLinks +
      "<joint name=\"j\" type=\"continuous\"><parent link=\"base\"/><child link=\"arm\"/>"
      "<mimic joint=\"ghost\"/></joint>\n"));
  EXPECT_NE(e.find("<joint name=\"j\"> <mimic joint>: 'ghost' is not a joint of this robot"), std::string::npos) << e;
}

// Loops used to reach urdfdom, which leaked the links of every such file and, with a root elsewhere,
// returned a model whose walk from the root never ended (a crash).
TEST_F(MalformedUrdf, LoopsAndSecondParentsAreRefusedBeforeUrdfdom) {
  const std::string joint = "<joint name=\"%s\" type=\"fixed\"><parent link=\"%s\"/><child link=\"%s\"/></joint>\n";
  const auto j = [&](const char* name, const char* parent, const char* child) {
    char buf[256];
    std::snprintf(buf, sizeof buf, joint.c_str(), name, parent, child);
    return std::string(buf);
  };
  // A root, then a loop hanging from it: urdfdom alone accepted this one.
  std::string e = error_of(write("loop_with_root.urdf", kTwoLinks + "<link name=\"hand\"/>\n" + j("a", "base", "arm") +
                                                        j("b", "arm", "hand") + j("c", "hand", "arm")));
  EXPECT_NE(e.find("loop_with_root.urdf: <joint name=\"c\">: link \"arm\" is already the child of joint \"a\""),
            std::string::npos) << e;
  EXPECT_NE(e.find("allowed: one parent joint per link"), std::string::npos) << e;
  // Every link a child: no root at all.
  e = error_of(write("loop.urdf", kTwoLinks + j("a", "base", "arm") + j("b", "arm", "base")));
  EXPECT_NE(e.find("loop.urdf: <joint name="), std::string::npos) << e;
  EXPECT_NE(e.find("into a loop of joints; allowed: links joined into one tree (no loops)"), std::string::npos) << e;
  e = error_of(write("self.urdf", kTwoLinks + j("s", "arm", "arm")));
  EXPECT_NE(e.find("<joint name=\"s\">: link \"arm\" is its own parent"), std::string::npos) << e;
  // The same two links in a chain load, so the check refuses only what it should.
  const RobotModel r = load_urdf(write("chain.urdf", kTwoLinks + j("a", "base", "arm")));
  EXPECT_EQ(r.links.size(), 2u);
}

TEST_F(MalformedUrdf, NotXmlAndAbsentFile) {
  std::ofstream(dir_ / "garbage.urdf") << "this is not xml <";
  std::string e = error_of(dir_ / "garbage.urdf");
  EXPECT_NE(e.find("garbage.urdf: not a valid URDF"), std::string::npos) << e;
  e = error_of(dir_ / "absent.urdf");
  EXPECT_NE(e.find("absent.urdf: cannot read"), std::string::npos) << e;
}

TEST(JointOrder, DepthFirstWithSiblingsByName) {
  // Joints listed out of order in the file: q's order is still depth-first, siblings by name.
  const fs::path dir = fs::temp_directory_path() / ("tactus_urdf_order_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "tree.urdf") << R"(<robot name="tree">
  <link name="root"/><link name="b"/><link name="a"/><link name="a_tip"/>
  <joint name="zz_a_tip" type="continuous"><parent link="a"/><child link="a_tip"/></joint>
  <joint name="to_b" type="continuous"><parent link="root"/><child link="b"/></joint>
  <joint name="to_a" type="continuous"><parent link="root"/><child link="a"/></joint>
</robot>)";
  const RobotModel r = load_urdf(dir / "tree.urdf");
  fs::remove_all(dir);
  ASSERT_EQ(r.dof(), 3);
  EXPECT_EQ(r.joints[static_cast<std::size_t>(r.movable[0])].name, "to_a");
  EXPECT_EQ(r.joints[static_cast<std::size_t>(r.movable[1])].name, "zz_a_tip");
  EXPECT_EQ(r.joints[static_cast<std::size_t>(r.movable[2])].name, "to_b");
  EXPECT_TRUE(std::isinf(r.joints[0].upper));
}

}  // namespace
}  // namespace tactus::robot
