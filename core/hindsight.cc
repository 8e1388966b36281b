#include "core/hindsight.h"

#include <stdexcept>
#include <string>

namespace optionher {

HindsightTransition TransitionOf(const GoalObs& before, const StepResult& step) {
  HindsightTransition tr;
  tr.obs = before.observation;
  tr.achieved = before.achieved_goal;
  tr.desired = before.desired_goal;
  tr.next_obs = step.obs.observation;
  tr.next_achieved = step.obs.achieved_goal;
  tr.env_reward = step.reward;
  return tr;
}

std::vector<PlannedRow> PlanPasses(int length, int copies, const RelabelStrategy& strategy, Rng& rng) {
  std::vector<PlannedRow> plan;
  plan.reserve(static_cast<size_t>(length) * static_cast<size_t>(copies > 0 ? copies : 0));
  for (int pass = 0; pass < copies; ++pass) {
    for (int t = 0; t < length; ++t) plan.push_back({t, strategy.Pick(t, length, rng)});
  }
  return plan;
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

}  // namespace

void CheckPlan(const EnvSpec& spec, const std::vector<HindsightTransition>& piece, const std::vector<PlannedRow>& plan) {
  CheckPiece(piece, spec);
  const int length = static_cast<int>(piece.size());
  for (const PlannedRow& row : plan) {
    const GoalPick& pick = row.pick;
    if (row.source < 0 || row.source >= length) throw std::logic_error("hindsight: a planned row's source is outside the piece");
    if (pick.goal_step < 0 || pick.goal_step >= length || pick.object_step < 0 || pick.object_step >= length) {
      throw std::logic_error("hindsight: relabel strategy picked a step outside the piece");
    }
  }
}

void RelabelPiece(const Wrapper& wrapper, const HindsightContext& ctx, const std::vector<HindsightTransition>& piece,
                  const RelabelStrategy& strategy, Rng& rng, std::vector<RelabelledRow>* out) {
  const int copies = wrapper.CopiesPerTransition(ctx.iteration);
  if (copies == 0 || piece.empty()) return;
  if (ctx.env == nullptr) throw std::logic_error("hindsight: HindsightContext has no env");
  CheckPlan(ctx.env->spec(), piece, {});
  if (!wrapper.Accepts(ctx, piece)) return;
  const std::vector<PlannedRow> plan = PlanPasses(static_cast<int>(piece.size()), copies, strategy, rng);
  CheckPlan(ctx.env->spec(), piece, plan);
  wrapper.MakeRows(ctx, piece, plan, out);
}

}  // namespace optionher
