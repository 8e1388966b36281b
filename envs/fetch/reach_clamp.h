// The arm's workspace, for a gripper that is simulated without its arm.
//
// The real Fetch arm stops the gripper where it cannot stretch further. Measured on the reference,
// every limit fits one rule: the wrist point (0.3049 m above the gripper link when the gripper
// points down) stays within `reach` of the shoulder-lift joint, in the half-plane (radius from the
// shoulder-pan axis, height). The grip site also never rises above 1.03 m, and the arm swings at
// most `max_pan` sideways (which reproduces the measured +y stop at y ≈ 1.41).
//
// The drive target is clamped into this set every step. The clamp keeps the target's direction
// from the pan axis and projects inside the half-plane, so a gripper pushed against the boundary
// slides along it, as the real arm does (e.g. rising to 1.03 m pulls it towards the robot).
#pragma once

#include "envs/fetch/vec3.h"

namespace optionher::fetch {

struct ReachLimits {
  double pan_axis_x = 0.0;
  double pan_axis_y = 0.7441;
  double shoulder_radius = 0.117;  // shoulder-lift joint, radially out from the pan axis
  double shoulder_z = 0.7934;
  double reach = 0.705;            // max distance wrist point ↔ shoulder-lift joint
  double wrist_above_link = 0.3049;
  double max_link_z = 1.05;        // grip site ≤ 1.03 m
  double max_pan = 0.95;           // rad either side of +x
};

// Limits for a robot whose base_link sits at world x = `robot_base_x`.
ReachLimits FetchReachLimits(double robot_base_x);

// Moves a gripper-link target into the workspace (unchanged when already inside).
Vec3 ClampToReach(const ReachLimits& limits, const Vec3& link_target);

}  // namespace optionher::fetch
