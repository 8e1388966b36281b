// Runs every probe family that applies to a task on both engines and pairs the results into the
// parity table.
#pragma once

#include <string>
#include <vector>

#include "envs/parity/parity_table.h"
#include "envs/parity/probe.h"

namespace optionher::parity {

// The families that apply to `env_name` (ProbeFamilies() order); empty for a non-Fetch env.
std::vector<const ProbeFamily*> FamiliesFor(const std::string& env_name);

// The measurements of every applicable family (or only those named in `only`) on one env.
std::vector<Measurement> Measure(GoalEnv& env, const ProbeSettings& settings, const std::vector<std::string>& only = {});

// Checks a request without running it: the env has probes, the families exist for it, the
// counts are valid and both envs can be built (their parameters validate). Throws UserError.
void ValidateParity(const std::string& env_name, const EngineSide& reference, const EngineSide& candidate,
                    const ProbeSettings& settings, const std::vector<std::string>& only = {});

// Validates, then (so bad parameters fail before anything runs), then measures both and
// pairs the rows. Throws UserError for an env no probe applies to or a family name that does not
// exist or does not apply.
ParityTable RunParity(const std::string& env_name, const EngineSide& reference, const EngineSide& candidate,
                      const ProbeSettings& settings, const std::vector<std::string>& only = {});

}  // namespace optionher::parity
