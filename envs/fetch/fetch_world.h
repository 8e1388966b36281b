// One episode's physical scene: floor, table, the task's object and the floating gripper, with
// the control step (drive + fingers + substeps) and the state read-outs the observation needs.
// A FetchWorld is built from scratch at every reset (see BulletScene for why).
#pragma once

#include <array>
#include <memory>

#include "envs/fetch/fetch_physics.h"
#include "envs/fetch/fetch_settings.h"
#include "envs/fetch/fetch_task.h"
#include "envs/fetch/reach_clamp.h"
#include "envs/fetch/vec3.h"

class btMultiBody;
class btRigidBody;
class btVector3;

namespace optionher::fetch {

class BulletScene;
class OrientationHold;

class FetchWorld : public FetchPhysics {
 public:
  // The gripper starts at the task's initial grip site with closed fingers; the object (if any)
  // rests on the table at `object_xy` with the identity orientation.
  FetchWorld(const FetchTask& task, const FetchSettings& settings, const std::array<double, 2>& object_xy);
  ~FetchWorld() override;
  FetchWorld(const FetchWorld&) = delete;
  FetchWorld& operator=(const FetchWorld&) = delete;

  // One control step. The drive target starts at the gripper's current position (targets never
  // accumulate), moves by `displacement` clamped into the arm's reach, and the weld drive drags the
  // gripper towards it during the substeps. `finger_opening_change` (metres) moves each
  // finger's servo target relative to its current opening; blocked fingers ignore it.
  void Step(const Vec3& displacement, double finger_opening_change) override;

  Vec3 GripSitePosition() const override;
  Vec3 GripSiteVelocity() const override;
  // (right, left) finger openings in metres and their rates; exactly 0 when blocked.
  std::array<double, 2> FingerPositions() const override;
  std::array<double, 2> FingerVelocities() const override;

  bool has_object() const override { return object_ != nullptr; }
  Vec3 ObjectPosition() const override;
  Vec3 ObjectVelocity() const override;
  Vec3 ObjectAngularVelocity() const override;
  std::array<double, 9> ObjectRotation() const override;  // row-major world rotation matrix

 private:
  // The force the object's contacts put on the gripper in the last physics step (from the
  // solver's impulses, which stay in the contact manifolds until the next step).
  btVector3 ObjectForceOnGripper() const;

  FetchSettings settings_;
  ReachLimits limits_;
  std::unique_ptr<BulletScene> scene_;
  btMultiBody* gripper_ = nullptr;
  OrientationHold* orientation_ = nullptr;
  double gripper_mass_ = 0.0;
  bool movable_fingers_ = false;
  btRigidBody* object_ = nullptr;
};

}  // namespace optionher::fetch
