// FetchSlide: place the gripper just behind the puck so that a vertical edge of the fingers, not
// a face, will touch it on the line to the goal (a flat face would send the puck along the face
// normal whatever the approach direction), wait until the gripper is still, then strike once
// with a speed chosen for the distance, and keep still while the puck slides.
#include <algorithm>
#include <cmath>

#include "envs/fetch/fetch_geometry.h"
#include "envs/fetch/scripted_policy.h"

namespace optionher::fetch {

namespace g = geometry;

namespace {

constexpr double kStrikeHeight = 0.422;  // fingertips 3.5 mm above the table
constexpr double kSafeHeight = 0.475;    // fingertips 1.65 cm above the puck
constexpr double kGap = 0.004;           // edge-to-puck gap before the strike
constexpr double kClearance = 0.05;      // xy distance to the puck centre that the fingers clear
constexpr double kBackoff = 0.03;        // start of the straight approach, behind the strike position
constexpr double kCreep = 0.008;         // step length of that approach
constexpr double kCloseEnough = 0.1;     // no strike needed: well within the 0.2 m success radius
// Half footprint of the closed fingers in world xy (x: finger width, y: both fingers' thickness).
constexpr double kHalfFootprintX = g::kFingerHalfExtents[2];
constexpr double kHalfFootprintY = g::kFingerPivotY - g::kFingerGeomOffsetY + g::kFingerHalfExtents[1];

// Strike speed against the distance the puck then slides, measured on this simulation at the
// default 10 × 4 ms (linear in between). The speed is the fraction f of a full action along the
// strike line: the action box allows f up to 1 / max(|u_x|, |u_y|) on a diagonal line u, which is
// what the farthest goals need.
struct StrikePoint {
  double travel;
  double speed;
};
constexpr StrikePoint kStrikeTable[] = {{0.055, 0.3}, {0.074, 0.35}, {0.095, 0.4}, {0.14, 0.5}, {0.20, 0.6},
                                        {0.264, 0.7}, {0.356, 0.8},  {0.435, 0.9}, {0.53, 1.0}, {0.70, 1.1},
                                        {0.90, 1.2},  {1.0, 1.3}};

double StrikeSpeed(double travel) {
  const auto* it = std::begin(kStrikeTable);
  if (travel <= it->travel) return it->speed;
  for (const auto* next = it + 1; next != std::end(kStrikeTable); ++it, ++next) {
    if (travel <= next->travel) {
      const double f = (travel - it->travel) / (next->travel - it->travel);
      return it->speed + f * (next->speed - it->speed);
    }
  }
  return it->speed;
}

double SignOrPlus(double x) { return x < 0 ? -1.0 : 1.0; }

class SlideScript : public ScriptedPolicy {
 public:
  void BeginEpisode() override { struck_ = false; }

  std::vector<double> Act(const GoalObs& obs) override {
    const ObsView v(obs);
    const Vec3 to_goal{v.goal[0] - v.object[0], v.goal[1] - v.object[1], 0.0};
    const double distance = NormXY(to_goal);
    if (struck_ || distance < kCloseEnough) return {0.0, 0.0, 0.0, 0.0};
    const Vec3 u = Scale(to_goal, 1.0 / distance);

    // The grip site such that the leading finger edge is kGap behind the puck, on the line.
    const Vec3 edge{kHalfFootprintX * SignOrPlus(u[0]), kHalfFootprintY * SignOrPlus(u[1]), 0.0};
    const Vec3 stage{v.object[0] - (g::kPuckRadius + kGap) * u[0] - edge[0],
                     v.object[1] - (g::kPuckRadius + kGap) * u[1] - edge[1], kStrikeHeight};
    const Vec3 error = Sub(stage, v.grip);
    if (NormXY(error) < 0.0015 && std::fabs(error[2]) < 0.002 && Norm(v.grip_velocity) < 0.02) {
      struck_ = true;
      const double fastest = 1.0 / std::max(std::fabs(u[0]), std::fabs(u[1]));
      const double speed = std::min(StrikeSpeed(distance), fastest);
      return {speed * u[0], speed * u[1], 0.0, 0.0};
    }
    // The last few centimetres are covered along the strike line from a point further back, so
    // the fingers only ever come near the puck from behind it.
    const Vec3 backoff = Sub(stage, Scale(u, kBackoff));
    const Vec3 from_stage = Sub(v.grip, stage);
    const bool on_line = NormXY(Sub(from_stage, Scale(u, Dot(from_stage, u)))) < 0.002 && Dot(from_stage, u) < 0.001;
    Vec3 target = stage;
    if (!(on_line && v.grip[2] < kStrikeHeight + 0.005)) {
      target = backoff;
      if (SegmentDistanceXY(v.grip, backoff, v.object) < kClearance) {
        // Rise first, then cross over the puck at a safe height and come down behind it.
        target = v.grip[2] < kSafeHeight - 0.005 ? Vec3{v.grip[0], v.grip[1], kSafeHeight}
                                                 : Vec3{backoff[0], backoff[1], kSafeHeight};
      }
    }
    Vec3 delta = Sub(target, v.grip);
    // Creep over the last centimetres: a gripper arriving fast coasts into the puck.
    if (target == stage && Norm(delta) > kCreep) delta = Scale(delta, kCreep / Norm(delta));
    const auto a = MoveBy(delta);
    return {a[0], a[1], a[2], 0.0};
  }

 private:
  bool struck_ = false;
};

}  // namespace

std::unique_ptr<ScriptedPolicy> MakeSlideScript() { return std::make_unique<SlideScript>(); }

}  // namespace optionher::fetch
