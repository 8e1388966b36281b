// FetchReach: move straight to the goal.
#include "envs/fetch/scripted_policy.h"

namespace optionher::fetch {

namespace {

class ReachScript : public ScriptedPolicy {
 public:
  std::vector<double> Act(const GoalObs& obs) override {
    const ObsView v(obs);
    const auto a = MoveBy(Sub(v.goal, v.grip));
    return {a[0], a[1], a[2], 0.0};
  }
};

}  // namespace

std::unique_ptr<ScriptedPolicy> MakeReachScript() { return std::make_unique<ReachScript>(); }

}  // namespace optionher::fetch
