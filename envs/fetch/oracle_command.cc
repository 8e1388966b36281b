// `optionher oracle`: the scripted controller's success rate on a Fetch task.
#include <iostream>

#include <fmt/format.h>

#include "core/cli/command.h"
#include "core/cli/options.h"
#include "core/errors.h"
#include "envs/commands/params_option.h"
#include "envs/fetch/command_support.h"
#include "envs/fetch/oracle_evaluation.h"

namespace optionher::fetch {

namespace {

int RunOracle(const std::vector<std::string>& args) {
  std::string env_name;
  std::string params_text;
  int episodes = 0;
  uint64_t seed = 0;
  po::options_description options("options");
  options.add_options()
      ("env", po::value(&env_name)->required(), "FetchReach | FetchPush | FetchSlide | FetchPickAndPlace")
      ("episodes", po::value(&episodes)->default_value(100), "number of episodes")
      ("seed", po::value(&seed)->default_value(0), "seed of the first reset")
      ("params", po::value(&params_text)->default_value("{}"), "env parameters as a JSON object")
      ("json", "print one JSON object");
  po::variables_map vm;
  if (!ParseCommandLine(args, "optionher oracle --env NAME [--episodes N] [--seed S] [--params JSON] [--json]",
                        options, vm)) {
    return 0;
  }
  if (episodes < 1) throw UserError("--episodes must be at least 1");
  const nlohmann::json params = ParseParamsOption(params_text);
  const auto env = MakeFetchEnv(env_name, params, "oracle");
  const OracleStats stats = EvaluateOracle(*env, episodes, seed);

  const EnvSpec& spec = env->spec();
  if (vm.count("json")) {
    nlohmann::json out = stats.ToJson();
    out["env"] = env_name;
    out["seed"] = seed;
    out["params"] = SettingsToJson(env->settings(), env->task());  // drive_gain as used
    out["distance_threshold"] = spec.distance_threshold;
    out["paper_success_threshold"] = spec.paper_success_threshold;
    std::cout << out.dump() << "\n";
  } else {
    std::cout << fmt::format("{}: scripted controller, {} episodes from seed {}\n", env_name, stats.episodes, seed)
              << fmt::format("  success (d < {} m):        {:5.1f}%  ({}/{})\n", spec.distance_threshold,
                             100.0 * stats.success_rate(), stats.successes, stats.episodes)
              << fmt::format("  paper success (d <= {} m): {:5.1f}%  ({}/{})\n", spec.paper_success_threshold,
                             100.0 * stats.paper_success_rate(), stats.paper_successes, stats.episodes)
              << fmt::format("  final distance: mean {:.4f} m, max {:.4f} m\n", stats.mean_final_distance,
                             stats.max_final_distance);
    if (spec.has_object) {
      std::cout << fmt::format("  object peak speed: mean {:.3f} m/s\n", stats.mean_peak_object_speed);
    }
  }
  return 0;
}

}  // namespace

OPTIONHER_REGISTER_COMMAND("oracle", "success rate of the scripted controller on a Fetch task", RunOracle);

}  // namespace optionher::fetch
