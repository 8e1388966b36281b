// The `2her` wrapper: HER plus a second, virtual object (the paper's 2HER), for envs with an object.
//
// While 2HER applies (the env has an object and iteration ≤ disable_after):
// - every relabelled row carries both virtual goals: the virtual object is the pre-action gripper
//   position at the pick's object_step, written over the object position and the object-relative
//   position of s_t, and the desired goal is the future achieved goal of the pick's goal_step;
// - its reward is r = Cr·r_obj + (1 − Cr)·r_goal, forced to 0 when r_goal = 0, where r_obj rewards
//   the gripper being at the virtual object and r_goal the real object being at the virtual goal;
// - on-policy rewards are shaped by the same formula from the post-action gripper and object.
// Afterwards (and always for envs without an object) it is plain HER on the goal reward.
#pragma once

#include "core/goal_env.h"
#include "core/params.h"
#include "plugins/hindsight_common/hindsight_wrapper.h"

namespace optionher {

class TwoHer : public HindsightWrapper {
 public:
  TwoHer(const Params& params, const EnvSpec& spec);
  static Schema ParamSchema();

  // Whether 2HER's rows and shaping apply at this 0-based iteration.
  bool Active(int iteration) const { return spec().has_object && iteration <= disable_after_; }

  double OnPolicyReward(const HindsightContext& ctx, const StepResult& step) const override;

  void MakeRows(const HindsightContext& ctx, const std::vector<HindsightTransition>& piece,
                const std::vector<PlannedRow>& plan, std::vector<RelabelledRow>* out) const override;

 private:
  double Combine(double object_reward, double goal_reward) const;

  double cr_;
  int disable_after_;
  bool shape_on_policy_reward_;
  bool object_reward_pre_action_;
};

}  // namespace optionher
