#include "plugins/option_critic/evaluation.h"

#include <vector>

namespace optionher::oc {

namespace {

int GreedyOption(const PolicyView& policy, const std::vector<float>& z) {
  std::vector<float> pi(policy.net->shape().options);
  ActingPolicy::OptionProbabilities(*policy.net, z.data(), policy.interest, pi.data());
  return Argmax(pi.data(), static_cast<int>(pi.size()));
}

}  // namespace

std::vector<EpisodeOutcome> EvaluateGreedy(GoalEnv& env, const PolicyView& policy, int episodes, uint64_t seed) {
  const EnvSpec& spec = env.spec();
  std::vector<EpisodeOutcome> result;
  std::vector<float> mean(spec.action_dim);
  for (int e = 0; e < episodes; ++e) {
    GoalObs obs = e == 0 ? env.Reset(seed) : env.Reset();
    std::vector<float> z = PolicyInput(policy, obs);
    int option = GreedyOption(policy, z);
    double episode_return = 0.0;
    int length = 0;
    StepResult step;
    for (int t = 0; t < spec.max_episode_steps; ++t) {
      ActingPolicy::ActionMean(*policy.net, z.data(), option, mean.data());
      step = env.Step(std::vector<double>(mean.begin(), mean.end()));
      episode_return += step.reward;
      ++length;
      if (step.terminated || step.truncated) break;
      z = PolicyInput(policy, step.obs);
      if (ActingPolicy::Termination(*policy.net, z.data(), option) > 0.5f) option = GreedyOption(policy, z);
    }
    result.push_back(ScoreEpisode(spec, step, episode_return, length));
  }
  return result;
}

}  // namespace optionher::oc
