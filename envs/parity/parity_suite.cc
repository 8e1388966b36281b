#include "envs/parity/parity_suite.h"

#include <algorithm>

#include <fmt/format.h>

#include "core/errors.h"
#include "core/registry.h"
#include "core/suggest.h"
#include "envs/parity/probes.h"

namespace optionher::parity {

namespace {

const std::string kReach = "FetchReach", kPush = "FetchPush", kSlide = "FetchSlide", kPick = "FetchPickAndPlace";

}  // namespace

const std::vector<ProbeFamily>& ProbeFamilies() {
  static const std::vector<ProbeFamily> families = {
      {"pressing", {kPush}, &ProbePressing},
      {"pushes", {kPush}, &ProbePushes},
      {"strikes", {kSlide}, &ProbeSlideStrikes},
      {"fingers", {kPick}, &ProbeFingers},
      {"velocity", {kReach, kPick}, &ProbeHeldVelocity},
      {"workspace", {kReach, kPush, kSlide, kPick}, &ProbeWorkspace},
      {"random",
       {kReach, kPush, kSlide, kPick},
       [](GoalEnv& env, const ProbeSettings& settings, Recorder& out) {
         RandomPolicyRows rows;
         rows.near_edge = env.spec().name != kSlide;  // Slide's table reaches back to x 0.70
         rows.blowups = env.spec().name == kPick;
         ProbeRandomPolicies(env, settings, rows, out);
       }},
  };
  return families;
}

std::vector<const ProbeFamily*> FamiliesFor(const std::string& env_name) {
  std::vector<const ProbeFamily*> out;
  for (const auto& family : ProbeFamilies()) {
    if (std::find(family.tasks.begin(), family.tasks.end(), env_name) != family.tasks.end()) out.push_back(&family);
  }
  return out;
}

std::vector<Measurement> Measure(GoalEnv& env, const ProbeSettings& settings, const std::vector<std::string>& only) {
  Recorder out;
  for (const ProbeFamily* family : FamiliesFor(env.spec().name)) {
    if (!only.empty() && std::find(only.begin(), only.end(), family->name) == only.end()) continue;
    family->run(env, settings, out);
  }
  return out.measurements();
}

void ValidateParity(const std::string& env_name, const EngineSide& reference, const EngineSide& candidate,
                    const ProbeSettings& settings, const std::vector<std::string>& only) {
  const auto families = FamiliesFor(env_name);
  if (families.empty()) {
    Catalogue::Get().Find("env", env_name);  // an unknown name: the registry's message, with a suggestion
    throw UserError(fmt::format("parity: no probe applies to '{}'; it compares the Fetch tasks {}, {}, {}, {}",
                                env_name, kReach, kPush, kSlide, kPick));
  }
  std::vector<std::string> names;
  for (const auto* family : families) names.push_back(family->name);
  for (const auto& name : only) {
    if (std::find(names.begin(), names.end(), name) == names.end()) {
      throw UserError(fmt::format("parity: no probe family '{}' for {}; it has: {}{}", name, env_name,
                                  JoinNames(names), DidYouMean(name, names)));
    }
  }
  if (settings.episodes < 1 || settings.blowup_episodes < 0) {
    throw UserError("parity: --episodes must be at least 1 and --blowup-episodes at least 0");
  }
  for (const EngineSide* side : {&reference, &candidate}) {
    const auto env = MakeEnv(env_name, side->params);
    ObservationFields fields(env->spec());  // throws for a non-Fetch layout
  }
}

ParityTable RunParity(const std::string& env_name, const EngineSide& reference, const EngineSide& candidate,
                      const ProbeSettings& settings, const std::vector<std::string>& only) {
  ValidateParity(env_name, reference, candidate, settings, only);
  std::vector<std::string> names;
  for (const auto* family : FamiliesFor(env_name)) names.push_back(family->name);
  const auto reference_env = MakeEnv(env_name, reference.params);
  const auto candidate_env = MakeEnv(env_name, candidate.params);
  ParityTable table;
  table.env = env_name;
  table.reference = reference;
  table.candidate = candidate;
  table.settings = settings.ToJson();
  table.settings["families"] = only.empty() ? names : only;
  table.rows = PairRows(Measure(*reference_env, settings, only), Measure(*candidate_env, settings, only));
  return table;
}

}  // namespace optionher::parity
