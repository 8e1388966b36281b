// PARITY §4: the edges of the workspace. Each constant action is held for a whole episode
// (50 steps) from the task's start; the grip site at t = 20 and t = 50 must be within 5 cm.
// From FetchReach/FetchPickAndPlace this is "Reach height", from FetchPush "table height".
#include <fmt/format.h>

#include "envs/parity/probes.h"

namespace optionher::parity {

namespace {

struct ConstantAction {
  const char* name;
  std::vector<double> action;
};

const ConstantAction kActions[] = {
    {"+x", {1, 0, 0, 0}},  {"-x", {-1, 0, 0, 0}}, {"+y", {0, 1, 0, 0}}, {"-y", {0, -1, 0, 0}},
    {"+z", {0, 0, 1, 0}},  {"-z", {0, 0, -1, 0}}, {"0", {0, 0, 0, 0}},
};

}  // namespace

void ProbeWorkspace(GoalEnv& env, const ProbeSettings& settings, Recorder& out) {
  const ObservationFields fields(env.spec());
  const int steps = env.spec().max_episode_steps;
  out.Group("workspace: grip site after a constant action held from the start");
  for (const auto& constant : kActions) {
    env.Reset(settings.seed);
    const auto obs = Hold(env, constant.action, steps);
    for (int t : {20, steps}) {
      out.Point(fmt::format("workspace/{}/t={}", constant.name, t), fmt::format("a = {}, t = {}", constant.name, t),
                fields.Grip(obs[t - 1].observation), Tolerance::Distance(0.05), 3);
    }
  }
}

}  // namespace optionher::parity
