// The contract every learner keeps (Algorithm in core/algorithm.h), as a check a test can call.
//
// The catalogue suite (learner_conformance_test.cc) runs it on every registered algorithm ×
// (no wrapper, each wrapper) × relabel strategy, each plugin with the small configuration it
// declares in PluginInfo::test_params, on the toy env of plugins/option_critic/testing. A learner
// calls it from its own test with the parameters and wrappers it wants covered:
//
//   TEST(Moc, KeepsTheLearnerContractWithThreeOptionsAndHer) {
//     conformance::CheckLearnerConformance({{"name", "moc3"}, {"env", "ToyPush"},
//                                           {"algorithm", {{"name", "moc"}, {"options", 3}, ...}},
//                                           {"wrappers", {{{"name", "her"}, {"k", 2}}}}});
//   }
//
// Failures are GoogleTest failures of the calling test, each traced with the rule it breaks.
#pragma once

#include <nlohmann/json.hpp>

namespace optionher::conformance {

// The rules, as docs/ADDING_A_PLUGIN.md states them.
inline constexpr const char* kLearnerRules =
    "the learner builds from the manifest; Iterate() returns a flat JSON object of numbers or arrays of numbers; "
    "after two iterations iterations_done() is 2 and env_steps() > 0; a fresh learner Load()ed from Save() has the "
    "same counters and its next Iterate() gives the same metrics as the original's (timings aside)";

// Builds the learner `raw_manifest` describes (validated first) with `seed` and checks the rules.
void CheckLearnerConformance(const nlohmann::json& raw_manifest, long long seed = 11);

}  // namespace optionher::conformance
