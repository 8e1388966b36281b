#include "envs/fetch/gripper_body.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>

#include "envs/fetch/bullet_vec.h"
#include "envs/fetch/fetch_geometry.h"

namespace optionher::fetch {

namespace g = geometry;

namespace {

// Torque cap of the orientation hold: far above what pushing a block or pressing on the table needs.
constexpr double kOrientationMaxTorque = 2000.0;
constexpr double kFingerKp = 30000.0;
constexpr double kFingerKd = 1000.0;
// The arm's inertia as felt at the gripper, carried by the palm (the body the weld drags): what
// the fingers' servos and the contacts push against. The weld is defined by accelerations, so
// this mass changes neither free motion nor sag; without it the 1.5 kg palm between two 4 kg
// fingers, no longer held in place by a rigid drive, recoils violently whenever the fingers hit
// their stops.
constexpr double kArmMassAtGripper = 20.0;
// Targets may lie 1 cm beyond the 5 cm stop, so an opening command presses the finger onto the stop
// (with 300 N) and opens it as fast as the reference does. (The reference allows 0.2 m, but its
// joint limits are soft springs; a 4500 N push would drive this one through its stop.)
constexpr double kFingerTargetMax = g::kFingerTravel + 0.01;

btVector3 BoxInertia(btCollisionShape* shape, double mass) {
  btVector3 inertia;
  shape->calculateLocalInertia(static_cast<btScalar>(mass), inertia);
  return inertia;
}

}  // namespace

btQuaternion GripperDownRotation() {
  const btScalar s = static_cast<btScalar>(std::sqrt(0.5));
  return btQuaternion(0, s, 0, s);
}

void ApplyFingerServos(btMultiBody* gripper, const std::array<double, 2>& targets) {
  for (int link : {kRightFinger, kLeftFinger}) {
    const double target = std::clamp(targets[link], 0.0, kFingerTargetMax);
    const double force =
        kFingerKp * (target - gripper->getJointPos(link)) - kFingerKd * gripper->getJointVel(link);
    gripper->addJointTorque(link, static_cast<btScalar>(force));
  }
}

btVector3 LinkToPalmCentre() { return quatRotate(GripperDownRotation(), btVector3(g::kPalmCentreX, 0, 0)); }

GripperHandles AddGripper(BulletScene& scene, const Vec3& link_origin, bool movable_fingers, double dt) {
  btCollisionShape* palm = scene.AddShape(std::make_unique<btBoxShape>(ToBt(g::kPalmHalfExtents)));
  btCollisionShape* finger = scene.AddShape(std::make_unique<btBoxShape>(ToBt(g::kFingerHalfExtents)));

  const double base_mass = g::kPalmMass + kArmMassAtGripper;
  auto body = std::make_unique<btMultiBody>(2, static_cast<btScalar>(base_mass), BoxInertia(palm, base_mass),
                                            /*fixedBase=*/false, /*canSleep=*/false);
  const btVector3 finger_inertia = BoxInertia(finger, g::kFingerMass);
  const btQuaternion same_orientation(0, 0, 0, 1);
  for (int link : {kRightFinger, kLeftFinger}) {
    const btScalar side = link == kRightFinger ? 1 : -1;
    // Pivot on the finger's side of the centre line (from the palm's centre of mass); the finger's
    // own centre sits 8 mm inwards of its pivot.
    const btVector3 pivot(static_cast<btScalar>(-g::kPalmCentreX), side * static_cast<btScalar>(g::kFingerPivotY), 0);
    const btVector3 pivot_to_centre(0, -side * static_cast<btScalar>(g::kFingerGeomOffsetY), 0);
    if (movable_fingers) {
      body->setupPrismatic(link, static_cast<btScalar>(g::kFingerMass), finger_inertia, -1, same_orientation,
                           btVector3(0, side, 0), pivot, pivot_to_centre, /*disableParentCollision=*/true);
    } else {
      body->setupFixed(link, static_cast<btScalar>(g::kFingerMass), finger_inertia, -1, same_orientation, pivot,
                       pivot_to_centre);
    }
  }
  body->finalizeMultiDof();
  body->setLinearDamping(0);
  body->setAngularDamping(0);
  body->setHasSelfCollision(false);  // fingers never touch each other or the palm
  const btVector3 palm_centre = ToBt(link_origin) + LinkToPalmCentre();
  body->setBaseWorldTransform(btTransform(GripperDownRotation(), palm_centre));
  btAlignedObjectArray<btQuaternion> scratch_rotations;
  btAlignedObjectArray<btVector3> scratch_origins;
  body->forwardKinematics(scratch_rotations, scratch_origins);

  GripperHandles handles;
  handles.body = scene.AddMultiBody(std::move(body));
  scene.AddCollider(handles.body, -1, palm, {g::kPalmFriction, g::kPalmSpinningFriction});
  for (int link : {kRightFinger, kLeftFinger}) {
    scene.AddCollider(handles.body, link, finger, {g::kFingerFriction, g::kFingerSpinningFriction});
  }

  handles.orientation =
      scene.AddConstraint(std::make_unique<OrientationHold>(handles.body, btMatrix3x3(GripperDownRotation())));
  handles.orientation->setMaxAppliedImpulse(static_cast<btScalar>(kOrientationMaxTorque * dt));

  handles.movable_fingers = movable_fingers;
  if (movable_fingers) {
    for (int link : {kRightFinger, kLeftFinger}) {
      scene.AddConstraint(std::make_unique<btMultiBodyJointLimitConstraint>(handles.body, link, 0,
                                                                            static_cast<btScalar>(g::kFingerTravel)));
    }
  }
  return handles;
}

}  // namespace optionher::fetch
