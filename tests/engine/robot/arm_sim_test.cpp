// The arm in the Bullet world: placed under the gripper, it follows the model's kinematics, holds
// itself up by gravity compensation alone, settles on a still Cartesian target within 2 mm, and
// keeps its joints inside their limits when the target is dragged past them.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <filesystem>
#include <string>

#include "engine/robot/arm_sim.hpp"
#include "engine/robot/urdf_loader.hpp"
#include "engine/scene/scene_spec.hpp"
#include "engine/world/world.hpp"
#include "tests/algorithms/dmp/allocation_counter.hpp"

namespace tactus::robot {
namespace {

namespace fs = std::filesystem;
constexpr double kPi = 3.14159265358979323846;
const fs::path kArm =
    fs::path(TACTUS_TEST_DATA_DIR).parent_path().parent_path() / "assets" / "robots" / "lwr4_arm.urdf";

Eigen::Isometry3d base_pose() {
  Eigen::Isometry3d b = Eigen::Isometry3d::Identity();
  b.translation() = Eigen::Vector3d(-0.5, 0.0, 0.75);  // on the table, 50 cm behind the hand
  return b;
}

Eigen::VectorXd rest() {
  Eigen::VectorXd q(7);
  q << 0.0, -0.34, 0.0, 1.57, 0.0, -1.23, 0.0;  // elbow up, hand pointing down over the table
  return q;
}

struct Rig {
  explicit Rig(scene::ImpedanceSpec imp = {}, const ArmControlParams& params = {})
      : spec(make_spec(imp)), world(spec, 7), arm(world, load_urdf(kArm), base_pose(), rest(), "flange", params) {}
  static scene::SceneSpec make_spec(const scene::ImpedanceSpec& imp) {
    scene::SceneSpec s = scene::load_scene("scrape");
    s.objects.clear();
    s.gripper.impedance = imp;
    return s;
  }
  scene::SceneSpec spec;
  world::World world;
  ArmSim arm;
};

void expect_within_limits(const ArmSim& arm, const Eigen::VectorXd& q, double tolerance_rad) {
  for (int i = 0; i < 7; ++i) {
    const Joint& j = arm.model().joints[static_cast<std::size_t>(arm.model().movable[static_cast<std::size_t>(i)])];
    EXPECT_LE(q[i], j.upper + tolerance_rad) << j.name;
    EXPECT_GE(q[i], j.lower - tolerance_rad) << j.name;
  }
}

TEST(ArmSim, BodiesFollowTheModelsKinematics) {
  Rig rig;
  rig.world.step_seconds(0.5);
  const Eigen::VectorXd q = rig.arm.q();
  const auto& gp = rig.world.gripper().params();
  const Eigen::Isometry3d model_hand = base_pose() * link_pose(rig.arm.model(), q, rig.arm.model().link_index("flange")) *
                                       gripper_hand_in_flange(gp.pad_size_y_m, gp.palm_gap_m, gp.palm_size_m.y());
  const Eigen::Isometry3d hand = rig.world.gripper().hand_pose();
  EXPECT_LT((model_hand.translation() - hand.translation()).norm(), 1e-3);
  EXPECT_LT(Eigen::AngleAxisd(model_hand.linear() * hand.linear().transpose()).angle(), 1e-3);
  // The inverse kinematics found the elbow-up posture of the rest posture.
  EXPECT_LT((q - rest()).cwiseAbs().maxCoeff(), 0.05) << q.transpose();
}

TEST(ArmSim, GravityCompensationAloneHoldsTheArm) {
  // No stiffness, a little damping: what a person feels when taking a gravity-compensated arm.
  Rig rig(scene::ImpedanceSpec{0.0, 5.0, 0.0, 0.2});
  const Eigen::Vector3d start = rig.world.gripper().hand_pose().translation();
  rig.world.step_seconds(1.0);
  const double drift = (rig.world.gripper().hand_pose().translation() - start).norm();
  EXPECT_LT(drift, 0.005);
  // The arm's own weight is held by the torques, the shoulder carrying the most.
  EXPECT_GT(std::abs(rig.arm.torques()[1]), 10.0);
}

TEST(ArmSim, EndEffectorSettlesWithin2mmOfAStillTarget) {
  Rig rig;
  Eigen::Isometry3d target = rig.world.gripper().hand_pose();
  target.translation() += Eigen::Vector3d(0.06, -0.05, -0.04);
  target.linear() = Eigen::AngleAxisd(10.0 * kPi / 180.0, Eigen::Vector3d::UnitZ()) * target.linear();
  rig.world.gripper().set_target(target);
  rig.world.step_seconds(4.0);
  const Eigen::Isometry3d hand = rig.world.gripper().hand_pose();
  const double error = (hand.translation() - target.translation()).norm();
  EXPECT_LT(error, 0.002) << "hand at " << hand.translation().transpose();
  EXPECT_LT(Eigen::AngleAxisd(target.linear() * hand.linear().transpose()).angle(), 1.0 * kPi / 180.0);
  EXPECT_LT(rig.world.gripper().hand_linear_velocity().norm(), 0.002);
  std::cout << "settled error " << 1000.0 * error << " mm\n";
}

TEST(ArmSim, TakesOverTheGrippersImpedanceAndGivesItBack) {
  scene::SceneSpec spec = Rig::make_spec({});
  world::World world(spec, 7);
  {
    ArmSim arm(world, load_urdf(kArm), base_pose(), rest(), "flange");
    EXPECT_EQ(world.gripper().impedance().stiffness_n_per_m, 0.0);  // no palm force of its own
    EXPECT_EQ(arm.impedance().stiffness_n_per_m, spec.gripper.impedance.stiffness_n_per_m);
    // A task commanding a new impedance on the gripper commands the arm.
    world.gripper().set_impedance(scene::ImpedanceSpec{300.0, 30.0, 20.0, 1.0});
    world.step();
    EXPECT_EQ(arm.impedance().stiffness_n_per_m, 300.0);
    EXPECT_EQ(world.gripper().impedance().stiffness_n_per_m, 0.0);
  }
  EXPECT_EQ(world.gripper().impedance().stiffness_n_per_m, 300.0);
}

// The control step (measure, kinematics, Jacobian, gravity, null space, torques) allocates
// nothing: the arm's rest-posture hold, no contact changing, so the world's step underneath has
// no reason to allocate either; one allocation per step would give 1000.
TEST(ArmSim, AControlStepAllocatesNothing) {
  if (!test::AllocationCounter::available()) GTEST_SKIP() << "malloc is interposed by a sanitizer";
  Rig rig;
  rig.world.step_seconds(0.2);
  test::AllocationCounter counter;
  counter.start();
  for (int i = 0; i < 1000; ++i) rig.world.step();
  EXPECT_LT(counter.stop(), 10u) << "allocations in 1000 steps";
}

// Once with the controller's repulsion near the limits, once with Bullet's hinge limits alone.
class DragPastLimit : public ::testing::TestWithParam<bool> {};

TEST_P(DragPastLimit, KeepsTheJointInside) {
  ArmControlParams params;
  if (!GetParam()) params.limit_stiffness_nm_per_rad = 0.0;
  Rig rig({}, params);
  const Eigen::Isometry3d start = rig.world.gripper().hand_pose();
  // Drag the hand towards the arm's own shoulder: reaching it would fold the elbow (a4) about
  // 126 deg, past its 120 deg limit.
  Eigen::Isometry3d end = start;
  end.translation() = base_pose() * Eigen::Vector3d(0.08, 0.0, 0.33);
  const int steps = 4000;
  double worst_violation = -10.0, closest = 10.0;
  std::string closest_joint;
  for (int k = 0; k <= steps; ++k) {
    const double s = std::min(1.0, k / (0.75 * steps));
    Eigen::Isometry3d target = start;
    target.translation() = (1 - s) * start.translation() + s * end.translation();
    rig.world.gripper().set_target(target);
    rig.world.step();
    const Eigen::VectorXd q = rig.arm.q();
    for (int i = 0; i < 7; ++i) {
      const Joint& j = rig.arm.model().joints[static_cast<std::size_t>(rig.arm.model().movable[static_cast<std::size_t>(i)])];
      const double margin = std::min(j.upper - q[i], q[i] - j.lower);
      worst_violation = std::max(worst_violation, -margin);
      if (margin < closest) {
        closest = margin;
        closest_joint = j.name;
      }
    }
  }
  std::cout << "closest to a limit: " << closest_joint << ", " << closest * 180 / kPi << " deg inside\n";
  // With the repulsion no joint reaches its limit; Bullet's hinge limits alone are soft by a few
  // hundredths of a degree to a tenth or so (0.12 deg measured) under the 120 N drag.
  EXPECT_LE(worst_violation, GetParam() ? 0.0 : 0.005);
  // The drag did press a joint into the last 0.1 rad before its limit (the controller's margin),
  // and against the limit itself when only the hinge holds it.
  EXPECT_LT(closest, GetParam() ? params.limit_margin_rad : 0.01);
  // The hand stopped short of the unreachable target.
  EXPECT_GT((rig.world.gripper().hand_pose().translation() - end.translation()).norm(), 0.005);
}

INSTANTIATE_TEST_SUITE_P(ArmSim, DragPastLimit, ::testing::Values(true, false),
                         [](const auto& info) { return info.param ? "WithRepulsion" : "HingeLimitsAlone"; });

}  // namespace
}  // namespace tactus::robot
