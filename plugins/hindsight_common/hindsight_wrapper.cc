#include "plugins/hindsight_common/hindsight_wrapper.h"

#include <algorithm>
#include <stdexcept>
#include <string>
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
  HindsightOptions o;
  o.k = static_cast<int>(params.Int("k"));
  o.k_decay = static_cast<int>(params.Int("k_decay"));
  o.filter = params.Bool("filter");
  o.relabel_boundary_pieces = params.Bool("relabel_boundary_pieces");
  o.post_action_achieved_slot = params.Bool("post_action_achieved_slot");
  o.filter_last_pre_action = params.Bool("filter_last_pre_action");
  return o;
}

std::vector<PlannedRow> PlanPasses(int length, int copies, const RelabelStrategy& strategy, Rng& rng) {
  std::vector<PlannedRow> plan;
  plan.reserve(static_cast<size_t>(length) * static_cast<size_t>(copies > 0 ? copies : 0));
  for (int pass = 0; pass < copies; ++pass) {
    for (int t = 0; t < length; ++t) plan.push_back({t, strategy.Pick(t, length, rng)});
  }
  return plan;
}

HindsightWrapper::HindsightWrapper(HindsightOptions options, EnvSpec spec)
    : options_(options), spec_(std::move(spec)) {}

int HindsightWrapper::CopiesPerTransition(int iteration) const {
  return EffectiveK(options_.k, options_.k_decay, iteration);
}

namespace {

// A malformed piece is a learner bug: say so instead of reading out of bounds.
void CheckPiece(const std::vector<HindsightTransition>& piece, const EnvSpec& spec) {
  const auto bad = [&](size_t t, const char* part) {
    throw std::logic_error("hindsight: transition " + std::to_string(t) + " of a piece has a " + part +
                           " of the wrong size for env '" + spec.name + "'");
  };
  for (size_t t = 0; t < piece.size(); ++t) {
    const HindsightTransition& tr = piece[t];
    if (static_cast<int>(tr.obs.size()) != spec.obs_dim) bad(t, "observation");
    if (static_cast<int>(tr.next_obs.size()) != spec.obs_dim) bad(t, "next observation");
    if (static_cast<int>(tr.achieved.size()) != spec.goal_dim) bad(t, "achieved goal");
    if (static_cast<int>(tr.next_achieved.size()) != spec.goal_dim) bad(t, "next achieved goal");
  }
}

void CheckPick(const GoalPick& pick, int length) {
  if (pick.goal_step < 0 || pick.goal_step >= length || pick.object_step < 0 || pick.object_step >= length) {
    throw std::logic_error("hindsight: relabel strategy picked a step outside the piece");
  }
}

}  // namespace

void HindsightWrapper::Relabel(const HindsightContext& ctx, const std::vector<HindsightTransition>& piece,
                               const RelabelStrategy& strategy, Rng& rng, std::vector<RelabelledRow>* out) const {
  const int copies = CopiesPerTransition(ctx.iteration);
  if (copies == 0 || piece.empty()) return;
  CheckPiece(piece, spec_);
  if (options_.filter && !PieceMoved(piece, spec_, options_.filter_last_pre_action)) return;
  if (ctx.env == nullptr) throw std::logic_error("hindsight: HindsightContext has no env");
  const int length = static_cast<int>(piece.size());
  const std::vector<PlannedRow> plan = PlanPasses(length, copies, strategy, rng);
  for (const PlannedRow& row : plan) CheckPick(row.pick, length);
  MakeRows(ctx, piece, plan, out);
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
