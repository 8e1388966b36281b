// DampFreeJoint against the decay MuJoCo gives the reference's object (damping 0.01 on its free
// joint); the MuJoCo engine's own object is checked in mujoco_world_test.cc.
#include "envs/fetch/free_joint_damping.h"

#include <cmath>
#include <memory>

#include <gtest/gtest.h>

#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btCylinderShape.h>

#include "envs/fetch/bullet_scene.h"
#include "envs/fetch/fetch_geometry.h"

namespace optionher::fetch {
namespace {

namespace g = geometry;

constexpr double kDt = 0.004;
constexpr int kSteps = 10;  // one control period

// A body in free space (nothing to touch), tilted so its own axes are not the world's, spun at
// `omega_local` (rad/s, body frame) about one of its principal axes and damped for one control
// period: its angular velocity in the body frame afterwards.
btVector3 SpinDown(std::unique_ptr<btCollisionShape> shape, const btVector3& omega_local, double damping) {
  BulletScene scene(20);
  btCollisionShape* s = scene.AddShape(std::move(shape));
  const btQuaternion tilt(btVector3(1, 2, 3).normalized(), 0.7);
  btRigidBody* body = scene.AddRigidBody(s, g::kObjectMass, btTransform(tilt, btVector3(0, 0, 2)), {1.0, 0.0});
  body->setAngularVelocity(body->getWorldTransform().getBasis() * omega_local);
  for (int i = 0; i < kSteps; ++i) {
    DampFreeJoint(*body, damping, kDt);
    scene.Step(kDt);
  }
  return body->getWorldTransform().getBasis().transpose() * body->getAngularVelocity();
}

std::unique_ptr<btCollisionShape> Block() {
  const auto h = static_cast<btScalar>(g::kBlockHalfSize);
  return std::make_unique<btBoxShape>(btVector3(h, h, h));
}

std::unique_ptr<btCollisionShape> Puck() {
  const auto r = static_cast<btScalar>(g::kPuckRadius);
  return std::make_unique<btCylinderShapeZ>(btVector3(r, r, static_cast<btScalar>(g::kPuckHalfHeight)));
}

double Decay(double damping, double inertia) { return std::exp(-damping * kDt * kSteps / inertia); }

// A 5 cm, 2 kg cube: I = m·(2·0.025)²/6 = 8.33e-4 kg·m², so the reference's 0.01 leaves 0.62 of
// its spin after one control period, about any axis.
TEST(FreeJointDamping, ASpinningBlockSlowsAsTheReferencesFreeJoint) {
  const double inertia = g::kObjectMass * std::pow(2 * g::kBlockHalfSize, 2) / 6;
  for (const btVector3& axis : {btVector3(0, 0, 1), btVector3(1, 0, 0)}) {
    const btVector3 omega = SpinDown(Block(), axis * 10, g::kObjectJointDamping);
    EXPECT_NEAR(omega.dot(axis), 10 * Decay(g::kObjectJointDamping, inertia), 1e-3);
    EXPECT_NEAR(10 * Decay(g::kObjectJointDamping, inertia), 6.19, 0.01);
  }
  EXPECT_NEAR(SpinDown(Block(), btVector3(0, 0, 10), 0.0).z(), 10.0, 1e-4) << "no damping, no decay";
}

// A puck's inertia about its axis (m·r²/2) is not that about a diameter (m·(3r² + h²)/12): each
// rotation decays at its own rate, which Bullet's isotropic angular damping could not give.
TEST(FreeJointDamping, APuckSpinsDownAtADifferentRateAboutItsAxisThanAboutADiameter) {
  const double r = g::kPuckRadius, h = 2 * g::kPuckHalfHeight, m = g::kObjectMass;
  const double about_axis = SpinDown(Puck(), btVector3(0, 0, 10), g::kObjectJointDamping).z();
  const double about_diameter = SpinDown(Puck(), btVector3(10, 0, 0), g::kObjectJointDamping).x();
  EXPECT_NEAR(about_axis, 10 * Decay(g::kObjectJointDamping, m * r * r / 2), 1e-3);
  EXPECT_NEAR(about_diameter, 10 * Decay(g::kObjectJointDamping, m * (3 * r * r + h * h) / 12), 1e-3);
  EXPECT_GT(about_axis - about_diameter, 0.2);
}

}  // namespace
}  // namespace optionher::fetch
