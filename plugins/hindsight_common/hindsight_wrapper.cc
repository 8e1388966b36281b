#include "plugins/hindsight_common/hindsight_wrapper.h"

#include <algorithm>
#include <utility>

#include "plugins/hindsight_common/k_schedule.h"
#include "plugins/hindsight_common/trajectory_filter.h"

namespace optionher {

Schema HindsightSchema() {
  return {
      Range(IntParam("k", 4, "relabelled copies of each transition at iteration 0 (reference --kher); 0 turns "
                             "relabelling off"),
            0, 1000),
      Range(IntParam("k_decay", 0, "k drops by one every k_decay iterations, k_eff = k - floor(n / k_decay); 0 "
                                   "keeps k constant (reference --kdecay, whose own default is 50)"),
            0, 1e9),
      BoolParam("filter", true, "relabel a piece only if its object moved by more than the env's "
                                "object_moved_tolerance (reference --hermvobj 1)"),
      BoolParam("relabel_boundary_pieces", true,
                "relabel the unfinished episode piece at each iteration boundary on its own, as the reference "
                "does; false keeps it and relabels the whole episode when it ends"),
      BoolParam("post_action_achieved_slot", true,
                "relabelled states carry ag_{t+1} in the achieved-goal slot, as the reference does; false puts "
                "ag_t there, as on-policy states have"),
      BoolParam("filter_last_pre_action", true,
                "the filter compares the first and the last pre-action states, as the reference does (a "
                "one-step piece never passes); false compares with the state after the final action"),
  };
}

HindsightOptions ReadHindsightOptions(const Params& params) {
  HindsightOptions o{};
  o.k = static_cast<int>(params.Int("k"));
  o.k_decay = static_cast<int>(params.Int("k_decay"));
  o.filter = params.Bool("filter");
  o.relabel_boundary_pieces = params.Bool("relabel_boundary_pieces");
  o.post_action_achieved_slot = params.Bool("post_action_achieved_slot");
  o.filter_last_pre_action = params.Bool("filter_last_pre_action");
  return o;
}

HindsightWrapper::HindsightWrapper(HindsightOptions options, EnvSpec spec)
    : options_(options), spec_(std::move(spec)) {}

int HindsightWrapper::CopiesPerTransition(int iteration) const {
  return EffectiveK(options_.k, options_.k_decay, iteration);
}

bool HindsightWrapper::Accepts(const HindsightContext& ctx, const std::vector<HindsightTransition>& piece) const {
  (void)ctx;
  return !options_.filter || PieceMoved(piece, spec_, options_.filter_last_pre_action);
}

void HindsightWrapper::AppendGoalRows(const HindsightContext& ctx, const std::vector<HindsightTransition>& piece,
                                      const std::vector<PlannedRow>& plan, std::vector<RelabelledRow>* out) const {
  const int g = spec_.goal_dim;
  const int n = static_cast<int>(plan.size());
  // Reward inputs for the batched call: the real outcome ag_{t+1} against the virtual goal.
  std::vector<double> achieved(static_cast<size_t>(n) * g), desired(static_cast<size_t>(n) * g);
  const size_t first = out->size();
  for (int i = 0; i < n; ++i) {
    const HindsightTransition& tr = piece[plan[i].source];
    const std::vector<double>& goal = piece[plan[i].pick.goal_step].next_achieved;
    std::copy(tr.next_achieved.begin(), tr.next_achieved.end(), achieved.begin() + static_cast<size_t>(i) * g);
    std::copy(goal.begin(), goal.end(), desired.begin() + static_cast<size_t>(i) * g);
    RelabelledRow row;
    row.source = plan[i].source;
    row.obs = tr.obs;
    row.desired = goal;
    row.achieved = options_.post_action_achieved_slot ? tr.next_achieved : tr.achieved;
    out->push_back(std::move(row));
  }
  std::vector<double> reward(n);
  ctx.env->ComputeReward(achieved.data(), desired.data(), n, reward.data());
  for (int i = 0; i < n; ++i) (*out)[first + i].reward = reward[i];
}

}  // namespace optionher
