#include "envs/fetch/friction_rules.h"

#include <algorithm>
#include <mutex>

#include <BulletCollision/CollisionDispatch/btCollisionObject.h>
#include <BulletCollision/CollisionDispatch/btManifoldResult.h>

namespace optionher::fetch {

namespace {

btScalar MaxFriction(const btCollisionObject* a, const btCollisionObject* b) {
  return std::max(a->getFriction(), b->getFriction());
}

btScalar MaxSpinningFriction(const btCollisionObject* a, const btCollisionObject* b) {
  return std::max(a->getSpinningFriction(), b->getSpinningFriction());
}

btScalar NoRollingFriction(const btCollisionObject*, const btCollisionObject*) { return 0; }

}  // namespace

void InstallMaxFrictionRule() {
  // Once per process, so envs built in parallel threads never write the globals concurrently.
  static std::once_flag installed;
  std::call_once(installed, [] {
    gCalculateCombinedFrictionCallback = &MaxFriction;
    gCalculateCombinedSpinningFrictionCallback = &MaxSpinningFriction;
    gCalculateCombinedRollingFrictionCallback = &NoRollingFriction;
  });
}

}  // namespace optionher::fetch
