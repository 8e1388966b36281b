// optionher evaluate RUN_DIR [--on JSON ...] [--episodes N] [--seed S] [--greedy] [--json]
//
// Runs the policy of a run's newest checkpoint (an option-critic learner: moc, ioc) without
// learning, on the env the run trained on or on variants of it (`--on '{"engine": "mujoco"}'`),
// and prints side by side what it does: success, and on object tasks the trajectory filter's
// pass rate, how often and how close the gripper gets to the object, how far the object moves
// and where the gripper goes. Every variant sees the same goals, starts and noise (policy_probe.h),
// so a difference between two columns is the env's answer to the same policy: a checkpoint
// trained on one engine, run on both, says whether that engine's physics is what its behaviour
// relies on.
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include "core/checkpoints.h"
#include "core/cli/command.h"
#include "core/cli/options.h"
#include "core/errors.h"
#include "core/json_text.h"
#include "core/manifest.h"
#include "core/runner.h"
#include "plugins/option_critic/option_critic.h"
#include "plugins/option_critic/policy_probe.h"

namespace optionher::oc {
namespace {

struct Column {
  std::string label;
  Json set;  // env parameters merged into the run's env block
  std::vector<ProbedEpisode> episodes;
  EnvSpec spec;
};

Json ParseVariant(const std::string& text) {
  const Json value = ParseJsonText(text, "--on");
  if (!value.is_object()) {
    throw UserError(fmt::format("--on takes a JSON object of env parameters, e.g. '{{\"engine\": \"mujoco\"}}'; got {}",
                                value.dump()));
  }
  if (value.contains("name")) throw UserError("--on cannot change the env's name: a policy acts on its own task");
  return value;
}

std::string Label(const Json& set) {
  if (set.empty()) return "as trained";
  std::string label;
  for (const auto& [key, value] : set.items()) label += fmt::format("{}{}={}", label.empty() ? "" : " ", key, value.dump());
  return label;
}

Column Probe(const Json& recorded, const Checkpoint& checkpoint, const Json& set, int episodes, uint64_t seed,
             bool greedy) {
  Json raw = recorded;
  for (const auto& [key, value] : set.items()) raw["env"][key] = value;
  const Manifest manifest = ResolveManifest(raw);
  std::unique_ptr<Algorithm> algorithm = BuildAlgorithm(manifest, checkpoint.record.seed);
  auto* learner = dynamic_cast<OptionCriticLearner*>(algorithm.get());
  if (!learner) {
    throw UserError(fmt::format("evaluate runs the option-critic learners (moc, ioc); this run's algorithm is '{}'",
                                manifest.algorithm.name));
  }
  learner->LoadPolicy(checkpoint.dir);
  std::unique_ptr<GoalEnv> env = BuildEnv(manifest);
  Column column{Label(set), set, ProbePolicy(*env, learner->policy(), episodes, seed, greedy), env->spec()};
  return column;
}

// One statistic per row: its label and its value in each column.
struct Statistic {
  std::string id, label;
  std::vector<double> values;
  int digits;
};

double Mean(const std::vector<ProbedEpisode>& eps, double (*f)(const ProbedEpisode&)) {
  double sum = 0.0;
  for (const ProbedEpisode& e : eps) sum += f(e);
  return eps.empty() ? 0.0 : sum / static_cast<double>(eps.size());
}

std::vector<Statistic> Statistics(const std::vector<Column>& columns) {
  std::vector<Statistic> rows;
  const auto add = [&](const std::string& id, const std::string& label, int digits, auto f) {
    Statistic s{id, label, {}, digits};
    for (const Column& c : columns) s.values.push_back(f(c));
    rows.push_back(std::move(s));
  };
  const auto mean = [&](const std::string& id, const std::string& label, int digits, double (*f)(const ProbedEpisode&)) {
    add(id, label, digits, [f](const Column& c) { return Mean(c.episodes, f); });
  };
  const EnvSpec& spec = columns.front().spec;
  mean("success_paper", fmt::format("success (d ≤ {:g} m at the end)", spec.paper_success_threshold), 3,
       [](const ProbedEpisode& e) { return e.success_paper ? 1.0 : 0.0; });
  if (spec.has_object) {
    mean("moved", fmt::format("object moved > {:g} m (the trajectory filter passes)", spec.object_moved_tolerance), 3,
         [](const ProbedEpisode& e) { return e.moved ? 1.0 : 0.0; });
    add("reached", fmt::format("gripper within {:g} m of the object at some step", spec.distance_threshold), 3,
        [&](const Column& c) {
          double n = 0;
          for (const ProbedEpisode& e : c.episodes) n += e.closest <= spec.distance_threshold;
          return n / static_cast<double>(c.episodes.size());
        });
    add("hit_rate", fmt::format("steps with the gripper within {:g} m of the object", spec.distance_threshold), 4,
        [](const Column& c) {
          double hits = 0, steps = 0;
          for (const ProbedEpisode& e : c.episodes) hits += e.hit_steps, steps += e.steps;
          return hits / steps;
        });
    mean("closest", "closest gripper-object distance (m)", 3, [](const ProbedEpisode& e) { return e.closest; });
    mean("distance", "mean gripper-object distance (m)", 3, [](const ProbedEpisode& e) { return e.mean_distance; });
    mean("displacement", "object displacement (mm)", 1, [](const ProbedEpisode& e) { return 1000.0 * e.displacement; });
  }
  const char* axes = "xyz";
  for (int i = 0; i < 3; ++i) {
    add(fmt::format("grip_mean.{}", axes[i]), fmt::format("gripper {} over the steps (m)", axes[i]), 3,
        [i](const Column& c) {
          double sum = 0;
          for (const ProbedEpisode& e : c.episodes) sum += e.grip_mean[i];
          return sum / static_cast<double>(c.episodes.size());
        });
  }
  for (int i = 0; i < 3; ++i) {
    add(fmt::format("grip_end.{}", axes[i]), fmt::format("gripper {} at the end (m)", axes[i]), 3, [i](const Column& c) {
      double sum = 0;
      for (const ProbedEpisode& e : c.episodes) sum += e.grip_end[i];
      return sum / static_cast<double>(c.episodes.size());
    });
  }
  const int options = static_cast<int>(columns.front().episodes.front().option_steps.size());
  for (int o = 0; o < options; ++o) {
    add(fmt::format("option_usage.{}", o), fmt::format("share of the steps option {} ran", o), 3, [o](const Column& c) {
      double mine = 0, steps = 0;
      for (const ProbedEpisode& e : c.episodes) mine += e.option_steps[o], steps += e.steps;
      return mine / steps;
    });
  }
  return rows;
}

int RunEvaluate(const std::vector<std::string>& args) {
  std::string run_dir;
  std::vector<std::string> variants;
  int episodes = 200;
  long long seed = 0;
  po::options_description options("options");
  options.add_options()("run", po::value(&run_dir)->required(), "a run folder (one seed: manifest.json, checkpoints/)")(
      "on", po::value(&variants)->composing(),
      "env parameters to change, as a JSON object; one column each (repeatable; default: the env as trained)")(
      "episodes", po::value(&episodes)->default_value(200), "episodes per column")(
      "seed", po::value(&seed)->default_value(0), "episode e is reset with seed + e; the noise streams follow it")(
      "greedy", "act as the evaluation does (greedy options, mean actions) instead of as the rollout does")(
      "json", "print one JSON object instead of the table");
  po::positional_options_description positional;
  positional.add("run", 1);
  po::variables_map vm;
  if (!ParseCommandLine(args, "optionher evaluate RUN_DIR [--on JSON ...] [--episodes N] [--seed S] [--greedy] [--json]",
                        options, vm, &positional)) {
    return 0;
  }
  if (episodes < 1) throw UserError("--episodes must be at least 1");
  if (seed < 0) throw UserError("--seed must be 0 or more");
  if (!std::filesystem::is_regular_file(std::filesystem::path(run_dir) / "manifest.json")) {
    std::vector<std::string> seeds;
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(run_dir, ec)) {
      const std::string name = entry.path().filename().string();
      if (entry.is_directory() && name.rfind("seed_", 0) == 0) seeds.push_back(name);
    }
    std::sort(seeds.begin(), seeds.end());
    throw UserError(fmt::format("'{}' is not a run folder (it has no manifest.json); give one seed's folder{}", run_dir,
                                seeds.empty() ? "" : fmt::format(" (here: {})", fmt::join(seeds, ", "))));
  }
  const Json recorded = LoadJsonFile(run_dir + "/manifest.json");
  const std::optional<Checkpoint> checkpoint = FindCheckpoint(run_dir);
  if (!checkpoint) throw UserError(fmt::format("'{}' has no checkpoint yet: nothing to evaluate", run_dir));
  std::vector<Json> sets;
  for (const std::string& v : variants) sets.push_back(ParseVariant(v));
  if (sets.empty()) sets.push_back(Json::object());

  const bool greedy = vm.count("greedy") > 0;
  std::vector<Column> columns;
  for (const Json& set : sets) {
    columns.push_back(Probe(recorded, *checkpoint, set, episodes, static_cast<uint64_t>(seed), greedy));
  }
  const std::vector<Statistic> rows = Statistics(columns);
  const std::string behaviour = greedy ? "greedy" : "stochastic";
  const std::string checkpoint_name = std::filesystem::path(checkpoint->dir).filename().string();

  if (vm.count("json")) {
    Json out = {{"run", run_dir},     {"checkpoint", checkpoint_name}, {"behaviour", behaviour},
                {"episodes", episodes}, {"seed", seed},                  {"columns", Json::array()}};
    for (const Column& c : columns) out["columns"].push_back({{"label", c.label}, {"env", c.set}});
    for (const Statistic& s : rows) out["rows"][s.id] = s.values;
    std::cout << out.dump(2) << "\n";
    return 0;
  }
  std::cout << fmt::format("{} ({}), {} policy, {} episodes per column, seed {}\n\n", run_dir, checkpoint_name,
                           behaviour, episodes, seed);
  std::cout << "| statistic |";
  for (const Column& c : columns) std::cout << " " << c.label << " |";
  std::cout << "\n|---|";
  for (size_t i = 0; i < columns.size(); ++i) std::cout << "---|";
  std::cout << "\n";
  for (const Statistic& s : rows) {
    std::cout << "| " << s.label << " |";
    for (double v : s.values) std::cout << fmt::format(" {:.{}f} |", v, s.digits);
    std::cout << "\n";
  }
  return 0;
}

}  // namespace

OPTIONHER_REGISTER_COMMAND("evaluate",
                           "run a checkpoint's policy on its env or variants of it (the other engine) and compare "
                           "what it does with the object",
                           RunEvaluate);

}  // namespace optionher::oc
