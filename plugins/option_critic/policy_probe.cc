#include "plugins/option_critic/policy_probe.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/episode_outcome.h"
#include "core/rng.h"

namespace optionher::oc {

namespace {

class ProbeActor {
 public:
  ProbeActor(const PolicyView& policy, const EnvSpec& spec, uint64_t seed, int episode, bool greedy)
      : policy_(policy),
        spec_(spec),
        greedy_(greedy),
        action_(Rng::Stream(seed, "probe.action." + std::to_string(episode))),
        option_(Rng::Stream(seed, "probe.option." + std::to_string(episode))),
        termination_(Rng::Stream(seed, "probe.termination." + std::to_string(episode))) {}

  void Observe(const GoalObs& obs) { z_ = PolicyInput(policy_, obs); }

  int ChooseOption() {
    std::vector<float> pi(policy_.net->shape().options);
    ActingPolicy::OptionProbabilities(*policy_.net, z_.data(), policy_.interest, pi.data());
    const int n = static_cast<int>(pi.size());
    return greedy_ ? Argmax(pi.data(), n) : SampleCategorical(pi.data(), n, option_);
  }

  std::vector<double> Act(int option) {
    const OptionCriticNetwork& net = *policy_.net;
    std::vector<float> mean(spec_.action_dim);
    ActingPolicy::ActionMean(net, z_.data(), option, mean.data());
    std::vector<double> a(mean.begin(), mean.end());
    if (greedy_) return a;
    const float* log_std = net.params() + net.layout().log_std() + static_cast<size_t>(option) * spec_.action_dim;
    for (int d = 0; d < spec_.action_dim; ++d) {
      a[d] = mean[d] + std::exp(log_std[d]) * static_cast<float>(action_.Normal());
    }
    return a;
  }

  bool Terminates(int option) {
    const float beta = ActingPolicy::Termination(*policy_.net, z_.data(), option);
    return greedy_ ? beta > 0.5f : termination_.Uniform() < beta;
  }

 private:
  const PolicyView& policy_;
  const EnvSpec& spec_;
  bool greedy_;
  Rng action_, option_, termination_;
  std::vector<float> z_;
};

}  // namespace

std::vector<ProbedEpisode> ProbePolicy(GoalEnv& env, const PolicyView& policy, int episodes, uint64_t seed,
                                       bool greedy) {
  const EnvSpec& spec = env.spec();
  std::vector<ProbedEpisode> result;
  for (int e = 0; e < episodes; ++e) {
    ProbeActor actor(policy, spec, seed, e, greedy);
    ProbedEpisode ep;
    ep.option_steps.assign(policy.net->shape().options, 0);
    GoalObs obs = env.Reset(seed + static_cast<uint64_t>(e));
    std::vector<double> object_start, object_last_pre_action;
    if (spec.has_object) {
      const double* o = obs.observation.data() + spec.object_pos_offset;
      object_start.assign(o, o + 3);
      ep.closest = INFINITY;
    }
    actor.Observe(obs);
    int option = actor.ChooseOption();
    StepResult step;
    for (int t = 0; t < spec.max_episode_steps; ++t) {
      if (spec.has_object) {
        const double* o = obs.observation.data() + spec.object_pos_offset;
        object_last_pre_action.assign(o, o + 3);
      }
      ++ep.option_steps[option];
      step = env.Step(actor.Act(option));
      ++ep.steps;
      const double* grip = step.obs.observation.data() + spec.gripper_pos_offset;
      for (int i = 0; i < 3; ++i) ep.grip_mean[i] += grip[i];
      if (spec.has_object) {
        const double distance = GoalDistance(grip, step.obs.observation.data() + spec.object_pos_offset, 3);
        ep.hit_steps += distance <= spec.distance_threshold ? 1 : 0;
        ep.closest = std::min(ep.closest, distance);
        ep.mean_distance += distance;
      }
      if (step.terminated || step.truncated) break;
      obs = step.obs;
      actor.Observe(obs);
      if (actor.Terminates(option)) option = actor.ChooseOption();
    }
    const double* grip = step.obs.observation.data() + spec.gripper_pos_offset;
    for (int i = 0; i < 3; ++i) {
      ep.grip_mean[i] /= ep.steps;
      ep.grip_end[i] = grip[i];
    }
    ep.success_paper = ScoreEpisode(spec, step, 0.0, ep.steps).success_paper;
    if (spec.has_object) {
      ep.mean_distance /= ep.steps;
      const double* end = step.obs.observation.data() + spec.object_pos_offset;
      ep.displacement = GoalDistance(end, object_start.data(), 3);
      for (int i = 0; i < 3; ++i) {
        ep.moved |= std::fabs(object_last_pre_action[i] - object_start[i]) > spec.object_moved_tolerance;
      }
    }
    result.push_back(std::move(ep));
  }
  return result;
}

}  // namespace optionher::oc
