// `optionher parity`: the same probes on two engines, side by side, each row judged against its
// tolerance. Exit status 0 when every judged row passes, 3 when one fails, 2 on bad input.
#include <iostream>
#include <sstream>

#include <fmt/format.h>

#include "core/atomic_file.h"
#include "core/cli/command.h"
#include "core/cli/options.h"
#include "core/errors.h"
#include "core/registry.h"
#include "envs/commands/params_option.h"
#include "envs/parity/parity_suite.h"

namespace optionher::parity {

namespace {

constexpr int kExitRowFailed = 3;

// "mujoco", "bullet", "bullet dt=0.002 substeps=20": the engine and whatever else was set.
std::string SideLabel(const nlohmann::json& params) {
  std::string label = params.contains("engine") && params["engine"].is_string() ? params["engine"].get<std::string>()
                                                                                : "bullet";
  for (const auto& [key, value] : params.items()) {
    if (key != "engine" && key != "model_dir") label += fmt::format(" {}={}", key, value.dump());
  }
  return label;
}

// A clear message when this build's env has no engine parameter (the MuJoCo engine is missing).
void CheckEngineParameter(const std::string& env_name, const nlohmann::json& params, const char* option) {
  if (!params.contains("engine")) return;
  const auto& schema = Catalogue::Get().Find("env", env_name).schema;
  for (const auto& spec : schema) {
    if (spec.name == "engine") return;
  }
  throw UserError(fmt::format("parity: {} has no 'engine' parameter in this build, so {} {} cannot select one; "
                              "compare two Bullet modes instead, e.g. --reference '{{\"substeps\": 20, \"dt\": "
                              "0.002}}' --candidate '{{}}'",
                              env_name, option, params.dump()));
}

std::vector<std::string> SplitList(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

int RunParityCommand(const std::vector<std::string>& args) {
  std::string env_name, reference_text, candidate_text, only_text, out_dir;
  ProbeSettings settings;
  po::options_description options("options");
  options.add_options()
      ("env", po::value(&env_name)->required(), "FetchReach | FetchPush | FetchSlide | FetchPickAndPlace")
      ("episodes", po::value(&settings.episodes)->default_value(1000), "random-policy episodes per policy")
      ("blowup-episodes", po::value(&settings.blowup_episodes)->default_value(5000),
       "FetchPickAndPlace: random episodes per policy for the blow-up check (at least --episodes)")
      ("seed", po::value(&settings.seed)->default_value(0), "reset seed of the probes (random episode e: seed + e)")
      ("reference", po::value(&reference_text)->default_value(R"({"engine": "mujoco"})"),
       "env parameters of the reference engine (JSON)")
      ("candidate", po::value(&candidate_text)->default_value("{}"),
       "env parameters of the engine compared with it (JSON; {} = Bullet, default mode)")
      ("only", po::value(&only_text)->default_value(""),
       "comma-separated probe families (pressing, pushes, strikes, fingers, velocity, workspace, random)")
      ("out", po::value(&out_dir)->default_value(""), "also write DIR/<env>.md and DIR/<env>.json (atomically)")
      ("json", "print the rows as one JSON object instead of the table");
  po::variables_map vm;
  if (!ParseCommandLine(args,
                        "optionher parity --env NAME [--episodes N] [--blowup-episodes N] [--seed S] "
                        "[--reference JSON] [--candidate JSON] [--only FAMILIES] [--json] [--out DIR]",
                        options, vm)) {
    return 0;
  }
  EngineSide reference{"", ParseParamsOption(reference_text)};
  EngineSide candidate{"", ParseParamsOption(candidate_text)};
  CheckEngineParameter(env_name, reference.params, "--reference");
  CheckEngineParameter(env_name, candidate.params, "--candidate");
  reference.label = SideLabel(reference.params);
  candidate.label = SideLabel(candidate.params);
  if (reference.label == candidate.label) {
    reference.label += " (reference)";
    candidate.label += " (candidate)";
  }
  const std::vector<std::string> only = SplitList(only_text);
  ValidateParity(env_name, reference, candidate, settings, only);
  if (!out_dir.empty()) MakeDirs(out_dir);  // before hours of work, not after

  std::cerr << fmt::format("parity: {}: {} vs {}, {} random episodes per policy\n", env_name, reference.label,
                           candidate.label, settings.episodes);
  const ParityTable table = RunParity(env_name, reference, candidate, settings, only);
  const std::string markdown = FormatMarkdown(table);
  const std::string json = TableToJson(table).dump(2) + "\n";
  if (!out_dir.empty()) {
    WriteFileAtomic(out_dir + "/" + env_name + ".md", markdown);
    WriteFileAtomic(out_dir + "/" + env_name + ".json", json);
  }
  std::cout << (vm.count("json") ? json : markdown);
  return table.Count(RowStatus::kFail) > 0 ? kExitRowFailed : 0;
}

}  // namespace

OPTIONHER_REGISTER_COMMAND("parity", "the parity statistics of a Fetch task on two engines, with tolerances",
                           RunParityCommand);

}  // namespace optionher::parity
