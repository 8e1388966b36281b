// FetchPush: get behind the block on the line from the block to the goal, then push along that
// line, steering back onto it as the block turns. Where the way to the pushing position crosses
// the block, go over it.
#include <algorithm>
#include <cmath>

#include "envs/fetch/scripted_policy.h"

namespace optionher::fetch {

namespace {

constexpr double kPushHeight = 0.425;  // grip site; fingertips 6.5 mm above the table
constexpr double kSafeHeight = 0.49;   // fingertips 2 cm above the block
constexpr double kStandoff = 0.06;     // grip site behind the block centre before a push
constexpr double kClearance = 0.05;    // xy distance to the block centre that the fingers clear
constexpr double kDone = 0.01;         // close enough: stop pushing

class PushScript : public ScriptedPolicy {
 public:
  void BeginEpisode() override { pushing_ = false; }

  std::vector<double> Act(const GoalObs& obs) override {
    const ObsView v(obs);
    const Vec3 to_goal{v.goal[0] - v.object[0], v.goal[1] - v.object[1], 0.0};
    const double distance = NormXY(to_goal);
    if (distance < kDone) return {0.0, 0.0, 0.0, 0.0};
    const Vec3 u = Scale(to_goal, 1.0 / distance);

    // Where the grip site sits relative to the block: along the push line and off it.
    const Vec3 offset{v.grip[0] - v.object[0], v.grip[1] - v.object[1], 0.0};
    const double along = Dot(offset, u);
    const Vec3 lateral = Sub(offset, Scale(u, along));
    const bool low = v.grip[2] < kPushHeight + 0.01;
    // Hysteresis: start pushing only when well placed, stop when clearly off the line.
    pushing_ = pushing_ ? (along < -0.025 && NormXY(lateral) < 0.02 && low)
                        : (along < -0.03 && along > -0.075 && NormXY(lateral) < 0.01 && low);

    Vec3 delta;
    if (pushing_) {
      delta = Sub(Scale(u, std::min(distance, kTravelPerFullAction)), Scale(lateral, 0.5));
      delta[2] = kPushHeight - v.grip[2];
    } else {
      const Vec3 stage{v.object[0] - kStandoff * u[0], v.object[1] - kStandoff * u[1], kPushHeight};
      const bool at_stage = NormXY(Sub(stage, v.grip)) < 0.01;
      const bool path_blocked = SegmentDistanceXY(v.grip, stage, v.object) < kClearance;
      Vec3 target = stage;
      if (!at_stage && path_blocked) {
        // Rise first, then cross over the block at a safe height.
        target = v.grip[2] < kSafeHeight - 0.01 ? Vec3{v.grip[0], v.grip[1], kSafeHeight}
                                                : Vec3{stage[0], stage[1], kSafeHeight};
      }
      delta = Sub(target, v.grip);
    }
    const auto a = MoveBy(delta);
    return {a[0], a[1], a[2], 0.0};
  }

 private:
  bool pushing_ = false;
};

}  // namespace

std::unique_ptr<ScriptedPolicy> MakePushScript() { return std::make_unique<PushScript>(); }

}  // namespace optionher::fetch
