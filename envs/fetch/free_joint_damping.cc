#include "envs/fetch/free_joint_damping.h"

#include <cmath>

#include <BulletDynamics/Dynamics/btRigidBody.h>

namespace optionher::fetch {

void DampFreeJoint(btRigidBody& body, double damping, double dt) {
  const double c_dt = damping * dt;
  // Bullet's shapes are built in their principal frame, so the inertia is diagonal there.
  const btVector3& inverse_inertia = body.getInvInertiaDiagLocal();
  const btMatrix3x3& basis = body.getWorldTransform().getBasis();
  btVector3 omega = basis.transpose() * body.getAngularVelocity();
  for (int axis = 0; axis < 3; ++axis) {
    omega[axis] *= static_cast<btScalar>(std::exp(-c_dt * inverse_inertia[axis]));
  }
  body.setAngularVelocity(basis * omega);
  body.setLinearVelocity(body.getLinearVelocity() * static_cast<btScalar>(std::exp(-c_dt * body.getInvMass())));
}

}  // namespace optionher::fetch
