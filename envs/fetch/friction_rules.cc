#include "envs/fetch/friction_rules.h"

#include <algorithm>
#include <mutex>

#include <BulletCollision/CollisionDispatch/btCollisionObject.h>
#include <BulletCollision/CollisionDispatch/btManifoldResult.h>
#include <BulletCollision/CollisionDispatch/btCollisionObjectWrapper.h>
#include <BulletDynamics/Dynamics/btDiscreteDynamicsWorld.h>
#include <BulletDynamics/Dynamics/btRigidBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

namespace optionher::fetch {

namespace {

btScalar MaxFriction(const btCollisionObject* a, const btCollisionObject* b) {
  return std::max(a->getFriction(), b->getFriction());
}

bool BothRigid(const btCollisionObject* a, const btCollisionObject* b) {
  return btMultiBodyLinkCollider::upcast(a) == nullptr && btMultiBodyLinkCollider::upcast(b) == nullptr;
}

// Bullet's rigid–rigid solver adds torsional friction only together with rolling friction, so
// with rolling friction on, the object–table pair must ask for no torsional friction explicitly.
btScalar MaxSpinningFriction(const btCollisionObject* a, const btCollisionObject* b) {
  return BothRigid(a, b) ? 0 : std::max(a->getSpinningFriction(), b->getSpinningFriction());
}

btScalar RigidRollingFriction(const btCollisionObject* a, const btCollisionObject* b) {
  return BothRigid(a, b) ? std::max(a->getRollingFriction(), b->getRollingFriction()) : 0;
}

// Called for every contact point Bullet adds or refreshes on a body flagged by
// UsePyramidalFriction. The solver keeps these directions (SOLVER_ENABLE_FRICTION_DIRECTION_CACHING
// with the point's LATERAL_FRICTION_INITIALIZED flag) instead of aligning the first with the
// sliding velocity, and clamps each to the point's combined friction times its normal impulse.
bool PyramidalFrictionDirections(btManifoldPoint& point, const btCollisionObjectWrapper* a, int, int,
                                 const btCollisionObjectWrapper* b, int, int) {
  if (!BothRigid(a->getCollisionObject(), b->getCollisionObject())) return false;
  const btVector3 normal = point.m_normalWorldOnB;
  btVector3 diagonal = btVector3(1, 1, 0) - normal * normal.dot(btVector3(1, 1, 0));
  if (diagonal.length2() < btScalar(1e-8)) return false;  // a wall along the diagonal: keep Bullet's rule
  point.m_lateralFrictionDir1 = diagonal.normalized();
  point.m_lateralFrictionDir2 = normal.cross(point.m_lateralFrictionDir1).normalized();
  point.m_contactPointFlags |= BT_CONTACT_FLAG_LATERAL_FRICTION_INITIALIZED;
  point.m_combinedFriction = MaxFriction(a->getCollisionObject(), b->getCollisionObject()) / btSqrt(btScalar(2));
  return true;
}

}  // namespace

void UsePyramidalFriction(btDiscreteDynamicsWorld& world, btRigidBody* body) {
  body->setCollisionFlags(body->getCollisionFlags() | btCollisionObject::CF_CUSTOM_MATERIAL_CALLBACK);
  world.getSolverInfo().m_solverMode |= SOLVER_ENABLE_FRICTION_DIRECTION_CACHING;
}

void InstallMaxFrictionRule() {
  // Once per process, so envs built in parallel threads never write the globals concurrently.
  static std::once_flag installed;
  std::call_once(installed, [] {
    gCalculateCombinedFrictionCallback = &MaxFriction;
    gCalculateCombinedSpinningFrictionCallback = &MaxSpinningFriction;
    gCalculateCombinedRollingFrictionCallback = &RigidRollingFriction;
    gContactAddedCallback = &PyramidalFrictionDirections;  // only for flagged bodies
  });
}

}  // namespace optionher::fetch
