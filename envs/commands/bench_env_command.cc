// `optionher bench env`: env steps per second on one core with uniform random actions, resetting
// every max_episode_steps (or when an episode ends earlier). Reset cost is included.
//
// An env with a choice of physics engines (its `engine` parameter) is timed on every engine in
// one run, unless --params names one, and the rates are compared; an engine that cannot be
// built here (the MuJoCo engine without its model files) is reported as skipped, with the reason.
#include <chrono>
#include <ctime>
#include <iostream>
#include <optional>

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

struct Timing {
  Json params;
  long long resets = 1;
  double seconds = 0.0;
  double cpu_seconds = 0.0;
};

Timing TimeEnv(GoalEnv& env, const Json& params, long long steps, uint64_t seed) {
  Rng rng = Rng::Stream(seed, "bench.actions");
  std::vector<double> action(env.spec().action_dim);
  Timing timing;
  timing.params = params;
  const std::clock_t cpu_start = std::clock();
  const auto start = std::chrono::steady_clock::now();
  env.Reset(seed);
  for (long long i = 0; i < steps; ++i) {
    for (double& a : action) a = rng.Uniform(-1.0, 1.0);
    const StepResult r = env.Step(action);
    if (r.terminated || r.truncated) {
      env.Reset();
      ++timing.resets;
    }
  }
  timing.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // CPU time as well: on a machine shared with other work the wall-clock rate understates the
  // env's own speed.
  timing.cpu_seconds = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  return timing;
}

// The engines to time: the one --params names, else every choice of the env's `engine`
// parameter (none for an env without one).
std::vector<std::string> EnginesToTime(const Schema& schema, const Json& given) {
  if (given.contains("engine")) return {given["engine"].get<std::string>()};
  for (const ParamSpec& spec : schema) {
    if (spec.name == "engine") return spec.choices;
  }
  return {""};
}

int RunBenchEnv(const std::vector<std::string>& args) {
  std::string env_name;
  std::string params_text;
  long long steps = 0;
  uint64_t seed = 0;
  po::options_description options("options");
  options.add_options()
      ("env", po::value(&env_name)->required(), "registered env name (see `optionher list`)")
      ("steps", po::value(&steps)->default_value(20000), "env steps to time (per engine)")
      ("seed", po::value(&seed)->default_value(0), "seed of the env and of the random actions")
      ("params", po::value(&params_text)->default_value("{}"),
       "env parameters as a JSON object; without \"engine\", every engine the env has is timed")
      ("json", "print one JSON object");
  po::variables_map vm;
  if (!ParseCommandLine(args, "optionher bench env --env NAME [--steps N] [--seed S] [--params JSON] [--json]", options,
                        vm)) {
    return 0;
  }
  if (steps < 1) throw UserError("--steps must be at least 1");
  const Schema& schema = Catalogue::Get().Find("env", env_name).schema;
  const Json given = ParseParamsOption(params_text);
  const std::vector<std::string> engines = EnginesToTime(schema, given);

  // Every engine's params are checked before anything is timed; an engine that cannot be built
  // is skipped only when it was not asked for by name.
  std::vector<std::pair<std::string, std::optional<Timing>>> results;
  std::vector<std::string> skipped_why;
  for (const std::string& engine : engines) {
    Json engine_params = given;
    if (!engine.empty()) engine_params["engine"] = engine;
    const Json params = ResolveParams(schema, engine_params, "env");
    std::unique_ptr<GoalEnv> env;
    try {
      env = MakeEnv(env_name, params);
    } catch (const UserError& e) {
      if (engines.size() == 1) throw;
      results.emplace_back(engine, std::nullopt);
      skipped_why.push_back(e.what());
      continue;
    }
    results.emplace_back(engine, TimeEnv(*env, params, steps, seed));
    skipped_why.emplace_back();
  }

  const auto rate = [steps](const Timing& t) { return steps / t.seconds; };
  const auto cpu_rate = [steps](const Timing& t) { return steps / t.cpu_seconds; };
  const std::optional<Timing>& first = results.front().second;
  if (vm.count("json")) {
    Json runs = Json::array();
    for (size_t i = 0; i < results.size(); ++i) {
      const auto& [engine, timing] = results[i];
      Json run = {{"engine", engine}};
      if (!timing) {
        run["skipped"] = skipped_why[i];
      } else {
        run.update({{"params", timing->params},
                    {"resets", timing->resets},
                    {"seconds", timing->seconds},
                    {"cpu_seconds", timing->cpu_seconds},
                    {"steps_per_second", rate(*timing)},
                    {"steps_per_cpu_second", cpu_rate(*timing)}});
        if (i > 0 && first) run["first_engine_speedup_cpu"] = cpu_rate(*first) / cpu_rate(*timing);
      }
      runs.push_back(run);
    }
    Json out = {{"env", env_name}, {"steps", steps}, {"engines", runs}};
    // The first (default) engine's numbers also at the top level, as for an env with one engine.
    if (first) {
      out.update({{"params", first->params},
                  {"resets", first->resets},
                  {"seconds", first->seconds},
                  {"cpu_seconds", first->cpu_seconds},
                  {"steps_per_second", rate(*first)},
                  {"steps_per_cpu_second", cpu_rate(*first)}});
    }
    std::cout << out.dump() << "\n";
    return 0;
  }
  for (size_t i = 0; i < results.size(); ++i) {
    const auto& [engine, timing] = results[i];
    const std::string label = engine.empty() ? env_name : fmt::format("{} [{}]", env_name, engine);
    if (!timing) {
      std::cout << fmt::format("{}: skipped: {}\n", label, skipped_why[i]);
      continue;
    }
    std::cout << fmt::format("{}: {} steps ({} resets) in {:.3f} s: {:.0f} env steps/s on one core "
                             "({:.0f} per CPU second)\n",
                             label, steps, timing->resets, timing->seconds, rate(*timing), cpu_rate(*timing));
  }
  for (size_t i = 1; i < results.size(); ++i) {
    if (first && results[i].second) {
      std::cout << fmt::format("{} / {}: {:.2f}x per CPU second ({:.2f}x wall clock)\n", results.front().first,
                               results[i].first, cpu_rate(*first) / cpu_rate(*results[i].second),
                               rate(*first) / rate(*results[i].second));
    }
  }
  return 0;
}

}  // namespace

OPTIONHER_REGISTER_COMMAND("bench env", "env steps per second with random actions (one core; every physics engine)",
                           RunBenchEnv);

}  // namespace optionher
