#include "envs/fetch/bullet_scene.h"

#include "envs/fetch/fetch_geometry.h"
#include "envs/fetch/fetch_settings.h"
#include "envs/fetch/friction_rules.h"

namespace optionher::fetch {

namespace {

// The scene holds a handful of bodies; Bullet's default pools (4096 manifolds and algorithms)
// would cost more to allocate at every reset than the whole episode's contacts need.
btDefaultCollisionConstructionInfo SmallPools() {
  btDefaultCollisionConstructionInfo info;
  info.m_defaultMaxPersistentManifoldPoolSize = 64;
  info.m_defaultMaxCollisionAlgorithmPoolSize = 64;
  return info;
}

// Calibrated on the lateral speed while pressing on the table (envs/fetch/bullet_parity_test.cc).
constexpr double kGripperFrictionCfm = 3.5e-4;

}  // namespace

BulletScene::BulletScene(int solver_iterations)
    : config_(std::make_unique<btDefaultCollisionConfiguration>(SmallPools())),
      dispatcher_(std::make_unique<btCollisionDispatcher>(config_.get())),
      broadphase_(std::make_unique<btDbvtBroadphase>()),
      solver_(std::make_unique<btMultiBodyConstraintSolver>()),
      world_(std::make_unique<btMultiBodyDynamicsWorld>(dispatcher_.get(), broadphase_.get(), solver_.get(),
                                                         config_.get())) {
  // GJK finds one contact point per pair and step; the puck (a cylinder, not a box) would then
  // stand and be struck on a single, arbitrary point of its rim. Perturbed re-runs give the full
  // contact patch every step.
  config_->setConvexConvexMultipointIterations(3, 3);
  InstallMaxFrictionRule();
  world_->setGravity(btVector3(0, 0, static_cast<btScalar>(geometry::kGravity)));
  btContactSolverInfo& info = world_->getSolverInfo();
  // The world's constructor has OR-ed SOLVER_USE_2_FRICTION_DIRECTIONS into m_solverMode; without
  // it a grasped block slides out along the one unconstrained tangent, so the mode is left alone.
  info.m_numIterations = solver_iterations;
  info.m_erp = static_cast<btScalar>(kConstraintErp);  // non-contact constraints
  info.m_erp2 = 0.2f;  // contacts
  info.m_frictionERP = 0.2f;
  info.m_linearSlop = 1e-5f;
  info.m_warmstartingFactor = 0.85f;
  info.m_leastSquaresResidualThreshold = 1e-7f;
  info.m_minimumSolverBatchSize = 0;
  info.m_globalCfm = 0.0f;
  // Soft friction for the contacts of the gripper (Bullet applies m_frictionCFM to multibody
  // contacts only; object–table contacts keep hard Coulomb friction). The reference's contacts
  // are soft constraints: below the friction cone they resist sliding like a damper, so a gripper
  // pressed hard onto the table still slides under the weld's pull, at a speed that falls with the
  // press depth (33 → 18 mm per step from a_z = 0 to −1 at a_y = 1) instead of sticking at
  // μ·N ≥ the pull. A CFM c makes each friction row a damper of 1/c N·s/m below μ·N.
  info.m_frictionCFM = static_cast<btScalar>(kGripperFrictionCfm);
}

BulletScene::~BulletScene() = default;

btCollisionShape* BulletScene::AddShape(std::unique_ptr<btCollisionShape> shape) {
  shape->setMargin(static_cast<btScalar>(geometry::kCollisionMargin));
  shapes_.push_back(std::move(shape));
  return shapes_.back().get();
}

btRigidBody* BulletScene::AddRigidBody(btCollisionShape* shape, double mass, const btTransform& pose,
                                       const SurfaceSpec& surface) {
  btVector3 inertia(0, 0, 0);
  if (mass > 0) shape->calculateLocalInertia(static_cast<btScalar>(mass), inertia);
  btRigidBody::btRigidBodyConstructionInfo info(static_cast<btScalar>(mass), nullptr, shape, inertia);
  info.m_startWorldTransform = pose;
  info.m_friction = static_cast<btScalar>(surface.friction);
  info.m_spinningFriction = static_cast<btScalar>(surface.spinning_friction);
  info.m_rollingFriction = static_cast<btScalar>(surface.rolling_friction);
  info.m_restitution = 0;
  info.m_linearDamping = 0;
  info.m_angularDamping = 0;
  auto body = std::make_unique<btRigidBody>(info);
  if (mass > 0) body->setActivationState(DISABLE_DEACTIVATION);
  world_->addRigidBody(body.get());
  rigid_bodies_.push_back(std::move(body));
  return rigid_bodies_.back().get();
}

btMultiBody* BulletScene::AddMultiBody(std::unique_ptr<btMultiBody> body) {
  world_->addMultiBody(body.get());
  multibodies_.push_back(std::move(body));
  return multibodies_.back().get();
}

btMultiBodyLinkCollider* BulletScene::AddCollider(btMultiBody* body, int link, btCollisionShape* shape,
                                                  const SurfaceSpec& surface) {
  auto collider = std::make_unique<btMultiBodyLinkCollider>(body, link);
  collider->setCollisionShape(shape);
  collider->setFriction(static_cast<btScalar>(surface.friction));
  collider->setSpinningFriction(static_cast<btScalar>(surface.spinning_friction));
  collider->setRollingFriction(0);
  collider->setRestitution(0);
  collider->setWorldTransform(link < 0 ? body->getBaseWorldTransform() : body->getLink(link).m_cachedWorldTransform);
  world_->addCollisionObject(collider.get(), btBroadphaseProxy::DefaultFilter, btBroadphaseProxy::AllFilter);
  if (link < 0) {
    body->setBaseCollider(collider.get());
  } else {
    body->getLink(link).m_collider = collider.get();
  }
  colliders_.push_back(std::move(collider));
  return colliders_.back().get();
}

}  // namespace optionher::fetch
