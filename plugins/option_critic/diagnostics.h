// The diagnostic metrics of an iteration (docs/METRICS.md, "Diagnostics"): what the policy did
// with the object, how much relabelling the filter let through and what reward the relabelled
// rows carry, and where the input normaliser stands on the goal slots. A metric that does not
// apply (no object, no relabelling this iteration) is left out, never written as 0.
#pragma once

#include <nlohmann/json.hpp>

#include "core/goal_env.h"
#include "plugins/option_critic/normaliser.h"
#include "plugins/option_critic/rollout.h"

namespace optionher::oc {

void AddRolloutDiagnostics(const EnvSpec& spec, const RolloutResult& rollout, nlohmann::json* metrics);

// μ and σ of the desired-goal and achieved-goal slots of the network input, per axis.
void AddNormaliserDiagnostics(const EnvSpec& spec, const RunningNormaliser& normaliser, nlohmann::json* metrics);

}  // namespace optionher::oc
