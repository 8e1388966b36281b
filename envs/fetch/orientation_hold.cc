#include "envs/fetch/orientation_hold.h"

#include <BulletDynamics/ConstraintSolver/btGeneric6DofSpring2Constraint.h>

namespace optionher::fetch {

OrientationHold::OrientationHold(btMultiBody* body, const btMatrix3x3& world_rotation)
    : btMultiBodyFixedConstraint(body, -1, static_cast<btRigidBody*>(nullptr), btVector3(0, 0, 0),
                                 btVector3(0, 0, 0), btMatrix3x3::getIdentity(), world_rotation) {}

void OrientationHold::createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                                           const btContactSolverInfo& info) {
  const btMatrix3x3 body_frame = m_bodyA->localFrameToWorld(-1, m_frameInA);
  const btVector3 body_origin = m_bodyA->getBasePos();
  btVector3 angle_error;
  btGeneric6DofSpring2Constraint::matrixToEulerXYZ(body_frame.inverse() * m_frameInB, angle_error);
  const btVector3 no_linear(0, 0, 0);
  // Rows 3–5 of the fixed constraint's six (its applied impulses are stored under those indices).
  for (int axis = 0; axis < 3; ++axis) {
    btMultiBodySolverConstraint& row = rows.expandNonInitializing();
    row.m_orgConstraint = this;
    row.m_orgDofIndex = 3 + axis;
    row.m_relpos1CrossNormal.setValue(0, 0, 0);
    row.m_contactNormal1.setValue(0, 0, 0);
    row.m_relpos2CrossNormal.setValue(0, 0, 0);
    row.m_contactNormal2.setValue(0, 0, 0);
    row.m_angularComponentA.setValue(0, 0, 0);
    row.m_angularComponentB.setValue(0, 0, 0);
    row.m_solverBodyIdA = data.m_fixedBodyId;
    row.m_solverBodyIdB = data.m_fixedBodyId;
    fillMultiBodyConstraint(row, data, nullptr, nullptr, body_frame.getColumn(axis), no_linear, body_origin,
                            body_origin, angle_error[axis], info, -m_maxAppliedImpulse, m_maxAppliedImpulse,
                            /*angConstraint=*/true);
  }
}

}  // namespace optionher::fetch
