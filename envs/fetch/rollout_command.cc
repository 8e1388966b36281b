// `optionher rollout`: record one Fetch episode as JSON (draw it with analysis/plot_rollout.py).
#include <iostream>

#include <fmt/format.h>

#include "core/atomic_file.h"
#include "core/cli/command.h"
#include "core/cli/options.h"
#include "envs/commands/params_option.h"
#include "envs/fetch/command_support.h"
#include "envs/fetch/rollout.h"

namespace optionher::fetch {

namespace {

int RunRollout(const std::vector<std::string>& args) {
  std::string env_name;
  std::string policy;
  std::string out_dir;
  std::string params_text;
  uint64_t seed = 0;
  po::options_description options("options");
  options.add_options()
      ("env", po::value(&env_name)->required(), "FetchReach | FetchPush | FetchSlide | FetchPickAndPlace")
      ("policy", po::value(&policy)->required(), "oracle (scripted controller) or random")
      ("out", po::value(&out_dir)->required(), "output folder; the episode goes to trajectory.json")
      ("seed", po::value(&seed)->default_value(0), "reset seed (and the random policy's seed)")
      ("params", po::value(&params_text)->default_value("{}"), "env parameters as a JSON object");
  po::variables_map vm;
  if (!ParseCommandLine(args, "optionher rollout --env NAME --policy oracle|random --out DIR [--seed S] [--params JSON]",
                        options, vm)) {
    return 0;
  }
  const auto env = MakeFetchEnv(env_name, ParseParamsOption(params_text), "rollout");
  const nlohmann::json trajectory = RecordRollout(*env, policy, seed);
  MakeDirs(out_dir);
  const std::string path = out_dir + "/trajectory.json";
  WriteFileAtomic(path, trajectory.dump(1) + "\n");
  std::cout << fmt::format("{}: {} policy, final distance {:.4f} m ({}) -> {}\n", env_name, policy,
                           trajectory["final_distance"].get<double>(),
                           trajectory["success"].get<bool>() ? "success" : "no success", path);
  return 0;
}

}  // namespace

OPTIONHER_REGISTER_COMMAND("rollout", "record one Fetch episode (gripper, fingers, object, goal) as JSON", RunRollout);

}  // namespace optionher::fetch
