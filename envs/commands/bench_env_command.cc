// `optionher bench env`: env steps per second on one core with uniform random actions, resetting
// every max_episode_steps (or when an episode ends earlier). Reset cost is included.
#include <chrono>
#include <ctime>
#include <iostream>

#include <fmt/format.h>

#include "core/cli/command.h"
#include "core/cli/options.h"
#include "core/errors.h"
#include "core/goal_env.h"
#include "core/registry.h"
#include "core/rng.h"
#include "envs/commands/params_option.h"

namespace optionher {

namespace {

int RunBenchEnv(const std::vector<std::string>& args) {
  std::string env_name;
  std::string params_text;
  long long steps = 0;
  uint64_t seed = 0;
  po::options_description options("options");
  options.add_options()
      ("env", po::value(&env_name)->required(), "registered env name (see `optionher list`)")
      ("steps", po::value(&steps)->default_value(20000), "env steps to time")
      ("seed", po::value(&seed)->default_value(0), "seed of the env and of the random actions")
      ("params", po::value(&params_text)->default_value("{}"), "env parameters as a JSON object")
      ("json", "print one JSON object");
  po::variables_map vm;
  if (!ParseCommandLine(args, "optionher bench env --env NAME [--steps N] [--seed S] [--params JSON] [--json]", options,
                        vm)) {
    return 0;
  }
  if (steps < 1) throw UserError("--steps must be at least 1");
  const Json params =
      ResolveParams(Catalogue::Get().Find("env", env_name).schema, ParseParamsOption(params_text), "env");
  const auto env = MakeEnv(env_name, params);
  const int action_dim = env->spec().action_dim;
  Rng rng = Rng::Stream(seed, "bench.actions");
  std::vector<double> action(action_dim);

  long long resets = 1;
  const std::clock_t cpu_start = std::clock();
  const auto start = std::chrono::steady_clock::now();
  env->Reset(seed);
  for (long long i = 0; i < steps; ++i) {
    for (double& a : action) a = rng.Uniform(-1.0, 1.0);
    const StepResult r = env->Step(action);
    if (r.terminated || r.truncated) {
      env->Reset();
      ++resets;
    }
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // CPU time as well: on a machine shared with other work the wall-clock rate understates the
  // env's own speed.
  const double cpu_seconds = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  const double rate = steps / seconds;

  if (vm.count("json")) {
    std::cout << Json{{"env", env_name},
                      {"params", params},
                      {"steps", steps},
                      {"resets", resets},
                      {"seconds", seconds},
                      {"cpu_seconds", cpu_seconds},
                      {"steps_per_second", rate},
                      {"steps_per_cpu_second", steps / cpu_seconds}}
                     .dump()
              << "\n";
  } else {
    std::cout << fmt::format("{}: {} steps ({} resets) in {:.3f} s: {:.0f} env steps/s on one core "
                             "({:.0f} per CPU second)\n",
                             env_name, steps, resets, seconds, rate, steps / cpu_seconds);
  }
  return 0;
}

}  // namespace

OPTIONHER_REGISTER_COMMAND("bench env", "env steps per second with random actions (one core)", RunBenchEnv);

}  // namespace optionher
