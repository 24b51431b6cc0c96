#pragma once
// Torsional friction of a pressed pad: one solver row per pad and held object that resists the
// object turning about the pad's normal, up to the torque a pressed foam patch can carry.
//
// Why not Bullet's own spinning friction: Bullet applies it only together with rolling friction,
// and adds three rows (spinning plus two rolling) to every contact point of the pair, which doubled
// the rows of a held tool and made it creep through the pads (about 4 mm per minute). One row per
// pad carries the same torque limit without either.
#include <BulletDynamics/ConstraintSolver/btTypedConstraint.h>

namespace tactus::world {

class PadTorsion : public btTypedConstraint {
 public:
  PadTorsion(btRigidBody& jaw, btRigidBody& object);

  // Sets the row for the coming step: `normal` the pad's normal in the world, `max_torque_impulse`
  // the largest torque impulse (N m s) the patch may apply in one step; 0 switches the row off.
  // `max_rolling_impulse` bounds the rolling resistance about the two tangent axes the same way.
  void set_limit(const btVector3& normal, btScalar max_torque_impulse, btScalar max_rolling_impulse);
  [[nodiscard]] btScalar max_torque_impulse() const { return max_torque_impulse_; }
  [[nodiscard]] btScalar max_rolling_impulse() const { return max_rolling_impulse_; }

  void getInfo1(btConstraintInfo1* info) override;
  void getInfo2(btConstraintInfo2* info) override;
  void setParam(int /*num*/, btScalar /*value*/, int /*axis*/) override {}
  [[nodiscard]] btScalar getParam(int /*num*/, int /*axis*/) const override { return 0; }

 private:
  btVector3 normal_{0, 0, 1};
  btScalar max_torque_impulse_ = 0;
  btScalar max_rolling_impulse_ = 0;
};

}  // namespace tactus::world
