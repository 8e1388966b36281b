// The floating two-finger Fetch gripper: a btMultiBody whose base is the palm and whose two links
// are the fingers, held pointing down by a constraint and moved by the weld drive (weld_drive.h),
// the counterpart of the reference's mocap weld.
#pragma once

#include <array>

#include "envs/fetch/bullet_scene.h"
#include "envs/fetch/orientation_hold.h"
#include "envs/fetch/vec3.h"

namespace optionher::fetch {

// Link indices, in the reference's observation order (right finger first).
inline constexpr int kRightFinger = 0;  // opens towards +y
inline constexpr int kLeftFinger = 1;   // opens towards -y

struct GripperHandles {
  btMultiBody* body = nullptr;
  // Keeps the palm in the down orientation; its position is left to the weld drive.
  OrientationHold* orientation = nullptr;
  // False when the gripper is blocked: the fingers are then welded shut.
  bool movable_fingers = false;
};

// The orientation the gripper keeps: rotated +90° about y, so the approach axis points down.
btQuaternion GripperDownRotation();

// Offset from the gripper link origin to the palm's centre of mass (the body's base position) in
// world coordinates, for the down orientation.
btVector3 LinkToPalmCentre();

// The finger actuators of PickAndPlace, as on the reference: position servos whose force is
// kp·(target - q) - kd·q̇ with kp = 30000 N/m and the joint damping kd = 1000 N·s/m. A
// proportional force matters: two saturated servos squeezing a block cancel each other, and the
// block and both fingers then slide sideways together as the gripper moves. Applied before every
// substep; `targets` are the (right, left) openings, clamped to [0, 0.06].
void ApplyFingerServos(btMultiBody* gripper, const std::array<double, 2>& targets);

// Builds the gripper with its link origin at `link_origin`, fingers closed. Blocked fingers are
// fixed links: they stay exactly shut, which is what the reference enforces after every step.
GripperHandles AddGripper(BulletScene& scene, const Vec3& link_origin, bool movable_fingers, double dt);

}  // namespace optionher::fetch
