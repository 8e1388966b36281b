// Owns one Bullet multibody world and everything in it, and destroys them in a safe order.
//
// A FetchWorld builds a fresh BulletScene at every reset: restoring body states into an old world
// is not enough for reproducibility, because the broadphase tree and the contact-pair order depend
// on the world's history. A new scene built by the same calls steps bit-for-bit identically.
#pragma once

#include <memory>
#include <vector>

#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>
#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/CollisionDispatch/btDefaultCollisionConfiguration.h>
#include <BulletCollision/CollisionShapes/btCollisionShape.h>
#include <BulletDynamics/Dynamics/btRigidBody.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

namespace optionher::fetch {

struct SurfaceSpec {
  double friction = 1.0;
  double spinning_friction = 0.0;
  double rolling_friction = 0.0;  // m: the largest restoring couple per unit normal force
};

class BulletScene {
 public:
  explicit BulletScene(int solver_iterations);
  ~BulletScene();
  BulletScene(const BulletScene&) = delete;
  BulletScene& operator=(const BulletScene&) = delete;

  btMultiBodyDynamicsWorld& world() { return *world_; }

  // Takes ownership of a shape and sets the project's small collision margin on it.
  btCollisionShape* AddShape(std::unique_ptr<btCollisionShape> shape);
  // mass 0 makes a static body. Dynamic bodies never sleep.
  btRigidBody* AddRigidBody(btCollisionShape* shape, double mass, const btTransform& pose, const SurfaceSpec& surface);
  btMultiBody* AddMultiBody(std::unique_ptr<btMultiBody> body);
  // Collider for a link (-1: the base) placed at the link's current pose, so the body's
  // forwardKinematics must have run since its pose was set.
  btMultiBodyLinkCollider* AddCollider(btMultiBody* body, int link, btCollisionShape* shape,
                                       const SurfaceSpec& surface);
  template <class Constraint>
  Constraint* AddConstraint(std::unique_ptr<Constraint> constraint) {
    Constraint* raw = constraint.get();
    world_->addMultiBodyConstraint(raw);
    constraints_.push_back(std::move(constraint));
    return raw;
  }

  // Exactly one physics step of `dt` (Bullet's own accumulator is never used).
  void Step(double dt) { world_->stepSimulation(static_cast<btScalar>(dt), 0, static_cast<btScalar>(dt)); }

 private:
  // Declaration order is construction order; the world is declared last so that it is destroyed
  // first, while the bodies it references and the broadphase it cleans up still exist.
  std::unique_ptr<btDefaultCollisionConfiguration> config_;
  std::unique_ptr<btCollisionDispatcher> dispatcher_;
  std::unique_ptr<btDbvtBroadphase> broadphase_;
  std::unique_ptr<btMultiBodyConstraintSolver> solver_;
  std::vector<std::unique_ptr<btCollisionShape>> shapes_;
  std::vector<std::unique_ptr<btRigidBody>> rigid_bodies_;
  std::vector<std::unique_ptr<btMultiBody>> multibodies_;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders_;
  std::vector<std::unique_ptr<btMultiBodyConstraint>> constraints_;
  std::unique_ptr<btMultiBodyDynamicsWorld> world_;
};

}  // namespace optionher::fetch
