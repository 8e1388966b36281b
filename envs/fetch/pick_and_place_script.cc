// FetchPickAndPlace: hover over the block with the fingers open, descend until the grip site is at
// the block's centre, close, then carry the block to the goal. If the block is lost, start over.
#include <algorithm>
#include <cmath>

#include "envs/fetch/scripted_policy.h"

namespace optionher::fetch {

namespace {

constexpr double kHover = 0.06;        // grip site above the block centre while aligning
constexpr double kOpen = 0.04;         // finger opening that clears the 5 cm block on both sides
constexpr int kCloseSteps = 3;         // an empty gripper shuts in 3 steps, on a block sooner
constexpr double kLostBlock = 0.03;    // block this far from the grip site: not held

class PickAndPlaceScript : public ScriptedPolicy {
 public:
  void BeginEpisode() override {
    phase_ = Phase::kApproach;
    closing_steps_ = 0;
  }

  std::vector<double> Act(const GoalObs& obs) override {
    const ObsView v(obs);
    const Vec3 to_block = Sub(v.object, v.grip);
    if ((phase_ == Phase::kClose || phase_ == Phase::kCarry) && Norm(to_block) > kLostBlock) {
      phase_ = Phase::kApproach;
    }
    const Vec3 hover = Add(v.object, {0.0, 0.0, kHover});
    const bool open = std::min(v.fingers[0], v.fingers[1]) > kOpen;
    Vec3 target = v.grip;
    double fingers = 1.0;  // open
    switch (phase_) {
      case Phase::kApproach:
        // Rise before moving sideways so the open fingers never sweep through the block.
        target = NormXY(to_block) > 0.01 && v.grip[2] < hover[2] - 0.005 ? Vec3{v.grip[0], v.grip[1], hover[2]}
                                                                         : hover;
        if (NormXY(to_block) < 0.005 && std::fabs(v.grip[2] - hover[2]) < 0.01 && open) phase_ = Phase::kDescend;
        break;
      case Phase::kDescend:
        target = v.object;
        if (Norm(to_block) < 0.006) {
          phase_ = Phase::kClose;
          closing_steps_ = 0;
        }
        break;
      case Phase::kClose:
        target = v.object;
        fingers = -1.0;
        if (++closing_steps_ >= kCloseSteps) phase_ = Phase::kCarry;
        break;
      case Phase::kCarry:
        // The block moves with the gripper, so steer the block itself onto the goal.
        target = Add(v.grip, Sub(v.goal, v.object));
        fingers = -1.0;
        break;
    }
    const auto a = MoveBy(Sub(target, v.grip));
    return {a[0], a[1], a[2], fingers};
  }

 private:
  enum class Phase { kApproach, kDescend, kClose, kCarry };
  Phase phase_ = Phase::kApproach;
  int closing_steps_ = 0;
};

}  // namespace

std::unique_ptr<ScriptedPolicy> MakePickAndPlaceScript() { return std::make_unique<PickAndPlaceScript>(); }

}  // namespace optionher::fetch
