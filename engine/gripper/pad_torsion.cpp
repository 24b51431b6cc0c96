#include "engine/gripper/pad_torsion.hpp"

namespace tactus::world {

PadTorsion::PadTorsion(btRigidBody& jaw, btRigidBody& object) : btTypedConstraint(CONTACT_CONSTRAINT_TYPE, jaw, object) {}

void PadTorsion::set_limit(const btVector3& normal, btScalar max_torque_impulse, btScalar max_rolling_impulse) {
  normal_ = normal;
  max_torque_impulse_ = max_torque_impulse;
  max_rolling_impulse_ = max_rolling_impulse;
}

void PadTorsion::getInfo1(btConstraintInfo1* info) {
  info->m_numConstraintRows = max_torque_impulse_ > 0 ? 3 : 0;
  info->nub = 0;
}

void PadTorsion::getInfo2(btConstraintInfo2* info) {
  // Relative angular velocity about the normal driven to zero; the impulse bounds are the
  // friction cone's torsional limit, so a stronger twist makes the tool turn (slip), not stick.
  btVector3 t0, t1;
  btPlaneSpace1(normal_, t0, t1);
  const btVector3 axes[3] = {normal_, t0, t1};
  for (int r = 0; r < 3; ++r) {
    const int at = r * info->rowskip;
    for (int k = 0; k < 3; ++k) {
      info->m_J1angularAxis[at + k] = axes[r][k];
      info->m_J2angularAxis[at + k] = -axes[r][k];
    }
    const btScalar limit = r == 0 ? max_torque_impulse_ : max_rolling_impulse_;
    info->m_constraintError[r * info->rowskip] = 0;
    info->m_lowerLimit[r * info->rowskip] = -limit;
    info->m_upperLimit[r * info->rowskip] = limit;
  }
}

}  // namespace tactus::world
