// PadTorsion against the hand-computed motion of a body twisted against a pad: below the bound the
// row holds it still, above it the excess torque alone accelerates it (d omega = (T dt - L) / I).
#include <gtest/gtest.h>

#include <btBulletDynamicsCommon.h>

#include <memory>

#include "engine/gripper/pad_torsion.hpp"

namespace tactus {
namespace {

struct TwistRig {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};
  btSphereShape shape{0.05};
  std::unique_ptr<btRigidBody> pad, tool;
  std::unique_ptr<world::PadTorsion> row;
  static constexpr double kDt = 1e-3;
  static constexpr double kInertia = 2e-4;  // kg m^2 about every axis

  TwistRig() {
    world.setGravity(btVector3(0, 0, 0));
    pad = std::make_unique<btRigidBody>(0.0, nullptr, &shape);  // static, like a jaw held by its slide
    tool = std::make_unique<btRigidBody>(0.5, nullptr, &shape, btVector3(kInertia, kInertia, kInertia));
    tool->setActivationState(DISABLE_DEACTIVATION);
    tool->setDamping(0, 0);
    world.addRigidBody(pad.get());
    world.addRigidBody(tool.get());
    row = std::make_unique<world::PadTorsion>(*pad, *tool);
    world.addConstraint(row.get(), true);
  }
  ~TwistRig() {
    world.removeConstraint(row.get());
    world.removeRigidBody(tool.get());
    world.removeRigidBody(pad.get());
  }
  // Steps n times with `torque` on the tool and the row's bounds set before every step.
  btVector3 spin(const btVector3& torque, double torsion_impulse, double rolling_impulse, int n) {
    for (int k = 0; k < n; ++k) {
      row->set_limit(btVector3(0, 0, 1), torsion_impulse, rolling_impulse);
      tool->applyTorque(torque);
      world.stepSimulation(kDt, 0, kDt);
    }
    return tool->getAngularVelocity();
  }
};

TEST(PadTorsion, HoldsATwistBelowItsBound) {
  TwistRig rig;
  const btVector3 w = rig.spin(btVector3(0, 0, 0.4), 0.5e-3, 0.0, 100);  // 0.4 N m against 0.5 N m
  EXPECT_NEAR(w.z(), 0.0, 1e-9);
}

TEST(PadTorsion, AboveItsBoundOnlyTheExcessTurnsTheTool) {
  TwistRig rig;
  const double torque = 0.8, bound = 0.5e-3;  // 0.8 N m against 0.5 N m
  const btVector3 w = rig.spin(btVector3(0, 0, torque), bound, 0.0, 100);
  EXPECT_NEAR(w.z(), 100 * (torque * TwistRig::kDt - bound) / TwistRig::kInertia, 1e-6);  // 150 rad/s
}

TEST(PadTorsion, RollingRowsBoundTheTwoPadAxesAndAZeroBoundSwitchesTheRowsOff) {
  TwistRig rig;
  // About the pad's x axis (a rolling axis) the rolling bound applies, not the torsion bound.
  btVector3 w = rig.spin(btVector3(0.3, 0, 0), 1.0, 0.1e-3, 10);
  EXPECT_NEAR(w.x(), 10 * (0.3 * TwistRig::kDt - 0.1e-3) / TwistRig::kInertia, 1e-6);
  TwistRig free_rig;
  w = free_rig.spin(btVector3(0, 0.3, 0.3), 0.0, 0.0, 10);  // no contact: the tool turns freely
  EXPECT_NEAR(w.y(), 10 * 0.3 * TwistRig::kDt / TwistRig::kInertia, 1e-6);
  EXPECT_NEAR(w.z(), 10 * 0.3 * TwistRig::kDt / TwistRig::kInertia, 1e-6);
}

}  // namespace
}  // namespace tactus
