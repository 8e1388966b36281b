// Dimensions, masses and contact coefficients of the simulated Fetch scene, taken from the
// reference model (robot.xml, shared.xml and the task XMLs of Gymnasium-Robotics).
//
// Gripper frame = MuJoCo's robot0:gripper_link frame: +x is the approach axis (world -z when the
// gripper points down), y the finger axis, +z points along world +x.
#pragma once

#include "envs/fetch/vec3.h"

namespace optionher::fetch::geometry {

// --- gripper -----------------------------------------------------------------------------
// Grip site (robot0:grip) in the gripper frame: the end-effector point of every observation.
inline constexpr double kGripSiteX = 0.02;
// The palm is the bounding box of gripper_link.stl; its centre is also the palm's centre of mass
// (MuJoCo's inertial frame sits 3 mm away from it).
inline constexpr Vec3 kPalmHalfExtents{0.061, 0.063, 0.0398};
inline constexpr double kPalmCentreX = -0.093;
inline constexpr double kPalmMass = 1.5175;
// Fingers: boxes on slide joints along ±y, 1.59 cm off the centre line, geometry 8 mm inwards,
// so the inner faces are 0.9 mm + q from the centre line.
inline constexpr Vec3 kFingerHalfExtents{0.0385, 0.007, 0.0135};
inline constexpr double kFingerPivotY = 0.0159;
inline constexpr double kFingerGeomOffsetY = 0.008;
inline constexpr double kFingerMass = 4.0;
inline constexpr double kFingerTravel = 0.05;  // joint range [0, 0.05] m per finger
inline constexpr double kFingerFriction = 1.0;
inline constexpr double kFingerSpinningFriction = 0.05;  // MuJoCo's condim-4 torsional friction
inline constexpr double kPalmFriction = 1.0;
inline constexpr double kPalmSpinningFriction = 0.005;

// --- objects -----------------------------------------------------------------------------
inline constexpr double kBlockHalfSize = 0.025;  // 5 cm cube
inline constexpr double kPuckRadius = 0.025;
inline constexpr double kPuckHalfHeight = 0.02;
inline constexpr double kObjectMass = 2.0;
inline constexpr double kObjectSpinningFriction = 0.005;
// The object's free joint: damping="0.01" on each of its six degrees of freedom. Negligible on the
// translations of a 2 kg object, but a 5 cm cube's spin decays at 0.01 / 8.3e-4 = 12 per second.
inline constexpr double kObjectJointDamping = 0.01;

// --- scene -------------------------------------------------------------------------------
inline constexpr double kGravity = -9.81;
// Collision margin for every shape. Bullet's default (4 cm) is larger than a finger is thick.
inline constexpr double kCollisionMargin = 0.001;

// --- timing ------------------------------------------------------------------------------
// One control step: the action's 5 cm scale and the velocity scaling of the observation refer
// to this period, whatever the physics timestep.
inline constexpr double kControlPeriod = 0.04;
inline constexpr double kActionScale = 0.05;  // metres commanded per step at |a| = 1

}  // namespace optionher::fetch::geometry
