#include "envs/fetch/reach_clamp.h"

#include <algorithm>
#include <cmath>

namespace optionher::fetch {

ReachLimits FetchReachLimits(double robot_base_x, double min_reach, double max_pan) {
  ReachLimits limits;
  // robot.xml: torso at -0.0869 from base_link, shoulder_pan_link at +0.1195 from the torso.
  limits.pan_axis_x = robot_base_x + 0.0326;
  limits.min_reach = min_reach;
  limits.max_pan = max_pan;
  return limits;
}

namespace {

// The smallest radius from the pan axis the gripper reaches with the wrist point `v` above the
// shoulder-lift joint: where |v| < min_reach the folded elbow keeps the wrist point on or outside
// the inner circle; higher or lower, nothing folds in the way.
double FoldRadius(const ReachLimits& limits, double v) {
  if (std::fabs(v) >= limits.min_reach) return 0.0;
  return limits.shoulder_radius + std::sqrt(limits.min_reach * limits.min_reach - v * v);
}

}  // namespace

Vec3 ClampToReach(const ReachLimits& limits, const Vec3& link_target) {
  const double dx = link_target[0] - limits.pan_axis_x;
  const double dy = link_target[1] - limits.pan_axis_y;
  const double pan = std::atan2(dy, dx);
  double radius = std::hypot(dx, dy);
  const double max_wrist_z = limits.max_link_z + limits.wrist_above_link;
  double wrist_z = link_target[2] + limits.wrist_above_link;
  const double u = radius - limits.shoulder_radius;
  const double v = wrist_z - limits.shoulder_z;
  if (std::fabs(pan) <= limits.max_pan && wrist_z <= max_wrist_z && std::hypot(u, v) <= limits.reach &&
      radius >= FoldRadius(limits, v)) {
    return link_target;  // inside: untouched, bit for bit
  }

  // In the (radius, wrist height) half-plane: cap the height, then pull the wrist point back
  // onto the reach circle around the shoulder-lift joint. The circle's centre lies below the
  // height cap, so the second step never breaks the first.
  wrist_z = std::min(wrist_z, max_wrist_z);
  const double v_capped = wrist_z - limits.shoulder_z;
  const double distance = std::hypot(u, v_capped);
  if (distance > limits.reach) {
    const double shrink = limits.reach / distance;
    radius = limits.shoulder_radius + u * shrink;
    wrist_z = limits.shoulder_z + v_capped * shrink;
  }

  // The folded elbow: where the wrist point is within `min_reach` of the shoulder-lift joint the
  // gripper stops moving towards the robot, at its height and sideways position (the reference's
  // arm neither slides round the pan axis nor along the inner circle there).
  double out_pan = pan;
  const double fold_radius = FoldRadius(limits, wrist_z - limits.shoulder_z);
  if (radius < fold_radius) {
    const double side = radius * std::sin(pan);
    const double ahead = std::sqrt(std::max(0.0, fold_radius * fold_radius - side * side));
    out_pan = std::atan2(side, ahead);
    radius = fold_radius;
  }
  const double clamped_pan = std::clamp(out_pan, -limits.max_pan, limits.max_pan);
  return {limits.pan_axis_x + radius * std::cos(clamped_pan), limits.pan_axis_y + radius * std::sin(clamped_pan),
          wrist_z - limits.wrist_above_link};
}

}  // namespace optionher::fetch
