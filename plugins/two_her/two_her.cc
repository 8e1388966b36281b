#include "plugins/two_her/two_her.h"

#include <cmath>
#include <memory>
#include <stdexcept>

#include "core/registry.h"

namespace optionher {

Schema TwoHer::ParamSchema() {
  Schema schema = HindsightSchema();
  schema.push_back(Range(DoubleParam("cr", 1.0, "weight Cr of the object reward in r = Cr·r_obj + (1 - Cr)·r_goal "
                                                "(reference --objcoeff; its README uses 0.8)"),
                         0.0, 1.0));
  schema.push_back(Range(IntParam("disable_after", 150, "2HER applies while iteration <= disable_after, then plain "
                                                        "HER on the goal reward; -1 never (reference --its2herdis)"),
                         -1, 1e9));
  schema.push_back(BoolParam("shape_on_policy_reward", true,
                             "while 2HER applies, on-policy rewards use the same Cr formula from the post-action "
                             "gripper and object positions, as the reference's env wrapper does"));
  schema.push_back(BoolParam("object_reward_pre_action", true,
                             "a relabelled row's object reward compares the pre-action gripper positions at t and "
                             "at object_step, as the reference does (object_step = t always scores 0); false "
                             "compares the gripper after the action at t with the virtual object"));
  return schema;
}

namespace {

// An env that declares an object must say where the positions 2HER reads and writes are.
void CheckObjectLayout(const EnvSpec& spec) {
  if (!spec.has_object) return;
  for (const int offset : {spec.gripper_pos_offset, spec.object_pos_offset, spec.object_rel_pos_offset}) {
    if (offset < 0 || offset + 3 > spec.obs_dim) {
      throw std::logic_error("env '" + spec.name + "' has an object but no valid gripper/object position offsets");
    }
  }
  // The object reward goes through the env's reward function on 3-D positions.
  if (spec.goal_dim != 3) throw std::logic_error("env '" + spec.name + "' has an object but goal_dim != 3");
}

// numpy.round(x, 8): round half to even at the eighth decimal.
double Round8(double x) { return std::nearbyint(x * 1e8) / 1e8; }

}  // namespace

TwoHer::TwoHer(const Params& params, const EnvSpec& spec)
    : HindsightWrapper(ReadHindsightOptions(params), spec),
      cr_(params.Double("cr")),
      disable_after_(static_cast<int>(params.Int("disable_after"))),
      shape_on_policy_reward_(params.Bool("shape_on_policy_reward")),
      object_reward_pre_action_(params.Bool("object_reward_pre_action")) {
  CheckObjectLayout(spec);
}

double TwoHer::Combine(double object_reward, double goal_reward) const {
  if (goal_reward == 0.0) return 0.0;
  return cr_ * object_reward + (1.0 - cr_) * goal_reward;
}

double TwoHer::OnPolicyReward(const HindsightContext& ctx, const StepResult& step) const {
  if (!shape_on_policy_reward_ || !Active(ctx.iteration)) return step.reward;
  if (ctx.env == nullptr) throw std::logic_error("2her: HindsightContext has no env");
  const std::vector<double>& next = step.obs.observation;
  if (static_cast<int>(next.size()) != spec().obs_dim) throw std::logic_error("2her: observation of the wrong size");
  double object_reward = 0.0;
  ctx.env->ComputeReward(next.data() + spec().gripper_pos_offset, next.data() + spec().object_pos_offset, 1,
                         &object_reward);
  return Combine(object_reward, step.reward);
}

void TwoHer::MakeRows(const HindsightContext& ctx, const std::vector<HindsightTransition>& piece,
                      const std::vector<PlannedRow>& plan, std::vector<RelabelledRow>* out) const {
  const size_t first = out->size();
  // The goal half of every row, with r_goal as its reward for now.
  AppendGoalRows(ctx, piece, plan, out);
  if (!Active(ctx.iteration)) return;

  const int grip = spec().gripper_pos_offset;
  const int object = spec().object_pos_offset;
  const int relative = spec().object_rel_pos_offset;
  const int n = static_cast<int>(plan.size());
  std::vector<double> gripper(3 * static_cast<size_t>(n)), virtual_object(3 * static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    const HindsightTransition& tr = piece[plan[i].source];
    const double* object_at = piece[plan[i].pick.object_step].obs.data() + grip;
    const double* gripper_at = (object_reward_pre_action_ ? tr.obs : tr.next_obs).data() + grip;
    std::vector<double>& obs = (*out)[first + i].obs;
    for (int j = 0; j < 3; ++j) {
      obs[object + j] = object_at[j];
      obs[relative + j] = Round8(object_at[j] - tr.obs[grip + j]);
      gripper[3 * i + j] = gripper_at[j];
      virtual_object[3 * i + j] = object_at[j];
    }
  }
  std::vector<double> object_reward(n);
  ctx.env->ComputeReward(gripper.data(), virtual_object.data(), n, object_reward.data());
  for (int i = 0; i < n; ++i) {
    RelabelledRow& row = (*out)[first + i];
    row.reward = Combine(object_reward[i], row.reward);
  }
}

OPTIONHER_REGISTER(Wrapper,
                   PluginInfo{"wrapper", "2her",
                              "HER with a second, virtual object goal and Cr-weighted rewards (2HER) for object tasks",
                              TwoHer::ParamSchema(), /*conflicts=*/{"her"}}
                       .WithConflictGroups({"goal_relabelling"})
                       .WithTestParams({{"k", 1}, {"filter", false}}),
                   [](const Params& params, const EnvSpec& spec) -> std::unique_ptr<Wrapper> {
                     return std::make_unique<TwoHer>(params, spec);
                   });

}  // namespace optionher
