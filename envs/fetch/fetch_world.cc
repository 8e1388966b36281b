#include "envs/fetch/fetch_world.h"

#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btCylinderShape.h>
#include <BulletCollision/CollisionShapes/btStaticPlaneShape.h>
#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>

#include "envs/fetch/bullet_scene.h"
#include "envs/fetch/bullet_vec.h"
#include "envs/fetch/fetch_geometry.h"
#include "envs/fetch/free_joint_damping.h"
#include "envs/fetch/friction_rules.h"
#include "envs/fetch/gripper_body.h"
#include "envs/fetch/weld_drive.h"

namespace optionher::fetch {

namespace g = geometry;

namespace {

// Grip site in the palm's centre-of-mass frame (the gripper body's base frame).
const btVector3 kGripSiteInPalm(static_cast<btScalar>(g::kGripSiteX - g::kPalmCentreX), 0, 0);

std::unique_ptr<btCollisionShape> ObjectShape(FetchObject object) {
  if (object == FetchObject::kPuck) {
    return std::make_unique<btCylinderShapeZ>(btVector3(static_cast<btScalar>(g::kPuckRadius),
                                                        static_cast<btScalar>(g::kPuckRadius),
                                                        static_cast<btScalar>(g::kPuckHalfHeight)));
  }
  const auto h = static_cast<btScalar>(g::kBlockHalfSize);
  return std::make_unique<btBoxShape>(btVector3(h, h, h));
}

}  // namespace

FetchWorld::FetchWorld(const FetchTask& task, const FetchSettings& settings, const std::array<double, 2>& object_xy)
    : settings_(settings),
      limits_(FetchReachLimits(task.robot_base_x, settings.arm_fold_reach, settings.arm_max_pan)),
      scene_(std::make_unique<BulletScene>(settings.solver_iterations)) {
  btTransform at_origin;
  at_origin.setIdentity();
  btCollisionShape* floor = scene_->AddShape(std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), 0));
  scene_->AddRigidBody(floor, 0, at_origin, {1.0, 0.0});

  btCollisionShape* table = scene_->AddShape(std::make_unique<btBoxShape>(ToBt(task.table.half_extents)));
  scene_->AddRigidBody(table, 0, btTransform(btQuaternion::getIdentity(), ToBt(task.table.centre)),
                       {task.table.friction, task.table.spinning_friction});

  if (HasObject(task)) {
    btCollisionShape* shape = scene_->AddShape(ObjectShape(task.object));
    const Vec3 start{object_xy[0], object_xy[1], task.object_rest_z};
    object_ = scene_->AddRigidBody(shape, g::kObjectMass, btTransform(btQuaternion::getIdentity(), ToBt(start)),
                                   {task.object_friction, g::kObjectSpinningFriction,
                                    settings.object_rolling_friction});
    if (settings.object_pyramidal_friction) UsePyramidalFriction(scene_->world(), object_);
    // Bullet turns the spring into each contact row's ERP and CFM (its contact-stiffness mode).
    if (settings.object_contact_stiffness > 0) {
      object_->setContactStiffnessAndDamping(static_cast<btScalar>(settings.object_contact_stiffness),
                                             static_cast<btScalar>(settings.object_contact_damping));
    }
  }

  // The grip site lies kGripSiteX along the approach axis, i.e. below the link origin.
  const Vec3 link_origin = Add(task.initial_grip, {0.0, 0.0, g::kGripSiteX});
  const GripperHandles gripper = AddGripper(*scene_, link_origin, !task.block_gripper, settings.dt);
  gripper_ = gripper.body;
  orientation_ = gripper.orientation;
  gripper_mass_ = TotalMass(*gripper_);
  movable_fingers_ = gripper.movable_fingers;
}

FetchWorld::~FetchWorld() = default;

void FetchWorld::Step(const Vec3& displacement, double finger_opening_change) {
  // As the reference's mocap: the target restarts at the gripper's current position (targets never
  // accumulate) and jumps by the clamped displacement; the weld drags the gripper after it.
  const btVector3 palm_offset = LinkToPalmCentre();
  const Vec3 link_target = ClampToReach(limits_, Add(FromBt(gripper_->getBasePos() - palm_offset), displacement));
  const btVector3 target = ToBt(link_target) + palm_offset;

  // Like the reference's actuators, the finger targets are relative to the current opening.
  const std::array<double, 2> finger_targets =
      movable_fingers_ ? std::array<double, 2>{gripper_->getJointPos(kRightFinger) + finger_opening_change,
                                               gripper_->getJointPos(kLeftFinger) + finger_opening_change}
                       : std::array<double, 2>{};
  const WeldDriveSpec weld;
  for (int s = 0; s < settings_.substeps; ++s) {
    btVector3 drive = WeldForce(weld, gripper_mass_, target, gripper_->getBasePos(), gripper_->getBaseVel());
    if (settings_.weld_object_rejection > 0 && object_ != nullptr) {
      drive -= ObjectForceOnGripper() * static_cast<btScalar>(settings_.weld_object_rejection);
    }
    gripper_->addBaseForce(drive);
    if (movable_fingers_) ApplyFingerServos(gripper_, finger_targets);
    if (settings_.object_joint_damping > 0 && object_ != nullptr) {
      DampFreeJoint(*object_, settings_.object_joint_damping, settings_.dt);
    }
    scene_->Step(settings_.dt);
  }
}

btVector3 FetchWorld::ObjectForceOnGripper() const {
  btVector3 impulse(0, 0, 0);
  btDispatcher* dispatcher = scene_->world().getDispatcher();
  for (int m = 0; m < dispatcher->getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(m);
    const bool object_is_a = manifold->getBody0() == object_;
    if (!object_is_a && manifold->getBody1() != object_) continue;
    const auto* other = btMultiBodyLinkCollider::upcast(object_is_a ? manifold->getBody1() : manifold->getBody0());
    if (other == nullptr || other->m_multiBody != gripper_) continue;
    for (int p = 0; p < manifold->getNumContacts(); ++p) {
      const btManifoldPoint& point = manifold->getContactPoint(p);
      // The solver's impulses act along +normal (and the friction directions) on body A.
      const btVector3 on_a = point.m_normalWorldOnB * point.getAppliedImpulse() +
                             point.m_lateralFrictionDir1 * point.m_appliedImpulseLateral1 +
                             point.m_lateralFrictionDir2 * point.m_appliedImpulseLateral2;
      impulse += object_is_a ? -on_a : on_a;
    }
  }
  return impulse / static_cast<btScalar>(settings_.dt);
}

Vec3 FetchWorld::GripSitePosition() const { return FromBt(gripper_->getBaseWorldTransform() * kGripSiteInPalm); }

Vec3 FetchWorld::GripSiteVelocity() const {
  const btVector3 arm = quatRotate(gripper_->getWorldToBaseRot().inverse(), kGripSiteInPalm);
  return FromBt(gripper_->getBaseVel() + gripper_->getBaseOmega().cross(arm));
}

std::array<double, 2> FetchWorld::FingerPositions() const {
  if (!movable_fingers_) return {0.0, 0.0};
  return {gripper_->getJointPos(kRightFinger), gripper_->getJointPos(kLeftFinger)};
}

std::array<double, 2> FetchWorld::FingerVelocities() const {
  if (!movable_fingers_) return {0.0, 0.0};
  return {gripper_->getJointVel(kRightFinger), gripper_->getJointVel(kLeftFinger)};
}

Vec3 FetchWorld::ObjectPosition() const { return FromBt(object_->getCenterOfMassPosition()); }
Vec3 FetchWorld::ObjectVelocity() const { return FromBt(object_->getLinearVelocity()); }
Vec3 FetchWorld::ObjectAngularVelocity() const { return FromBt(object_->getAngularVelocity()); }

std::array<double, 9> FetchWorld::ObjectRotation() const {
  const btMatrix3x3& m = object_->getWorldTransform().getBasis();
  std::array<double, 9> out{};
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) out[r * 3 + c] = m[r][c];
  }
  return out;
}

}  // namespace optionher::fetch
