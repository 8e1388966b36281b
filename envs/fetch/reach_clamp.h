// The arm's workspace, for a gripper that is simulated without its arm.
//
// The real Fetch arm stops the gripper where it cannot stretch further. Measured on the reference,
// the limits fit a few rules: the wrist point (0.3049 m above the gripper link when the gripper
// points down) stays within `reach` of the shoulder-lift joint, in the half-plane (radius from the
// shoulder-pan axis, height), and near the shoulder's height at least `min_reach` from it (the
// folded elbow); the grip site never rises above 1.03 m, and the arm swings at most `max_pan`
// sideways about the shoulder-pan axis.
//
// The drive target is clamped into this set every step. The clamp keeps the target's direction
// from the pan axis and projects inside the half-plane, so a gripper pushed against the boundary
// slides along it, as the real arm does (e.g. rising to 1.03 m pulls it towards the robot).
#pragma once

#include "envs/fetch/vec3.h"

namespace optionher::fetch {

// The defaults of the env parameters arm_fold_reach and arm_max_pan. The fold radius puts the stop
// of a gripper driven towards the robot at table height where the reference's elbow reaches its
// limit (x ≈ 1.03 in FetchPush); the swing limit is the reference's shoulder-pan joint range.
inline constexpr double kArmFoldReach = 0.20;
inline constexpr double kArmMaxPan = 1.6056;
// What runs made before those parameters existed used: no fold stop, a 0.95 rad swing.
inline constexpr double kLegacyArmFoldReach = 0.0;
inline constexpr double kLegacyArmMaxPan = 0.95;

struct ReachLimits {
  double pan_axis_x = 0.0;
  double pan_axis_y = 0.7441;
  double shoulder_radius = 0.117;  // shoulder-lift joint, radially out from the pan axis
  double shoulder_z = 0.7934;
  double reach = 0.705;            // max distance wrist point ↔ shoulder-lift joint
  double wrist_above_link = 0.3049;
  double max_link_z = 1.05;        // grip site ≤ 1.03 m
  double min_reach = kArmFoldReach;  // min distance wrist point ↔ shoulder-lift joint (elbow folded)
  double max_pan = kArmMaxPan;       // rad either side of +x
};

// Limits for a robot whose base_link sits at world x = `robot_base_x`, with the fold and swing
// limits of the env's `arm_fold_reach` and `arm_max_pan`.
ReachLimits FetchReachLimits(double robot_base_x, double min_reach = kArmFoldReach, double max_pan = kArmMaxPan);

// Moves a gripper-link target into the workspace (unchanged when already inside).
Vec3 ClampToReach(const ReachLimits& limits, const Vec3& link_target);

}  // namespace optionher::fetch
