// optionher bench learner MANIFEST [--iterations N] [--seed S] [--set path=value ...] [--json]
//
// Builds the learner a manifest describes and times whole iterations, split into rollout (env
// steps and acting), relabel (hindsight wrappers) and update (everything after the rollout).
#include <chrono>
#include <iostream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/cli/command.h"
#include "core/cli/options.h"
#include "core/errors.h"
#include "core/manifest.h"
#include "core/runner.h"

namespace optionher::oc {
namespace {

struct Split {
  double rollout = 0, relabel = 0, update = 0, total = 0;
};

int RunBenchLearner(const std::vector<std::string>& args) {
  po::options_description options("options");
  std::string path;
  std::vector<std::string> sets;
  int iterations = 3;
  long long seed = 0;
  options.add_options()("manifest", po::value(&path)->required(), "manifest file")(
      "iterations", po::value(&iterations)->default_value(3), "iterations to time")(
      "seed", po::value(&seed)->default_value(0), "run seed")(
      "set", po::value(&sets)->composing(), "override a parameter: path=value (repeatable)")(
      "json", "print one JSON object instead of a table");
  po::positional_options_description positional;
  positional.add("manifest", 1);
  po::variables_map vm;
  if (!ParseCommandLine(args, "optionher bench learner MANIFEST [--iterations N] [--seed S] [--set path=value ...] [--json]",
                        options, vm, &positional)) {
    return 0;
  }
  if (iterations < 1) throw UserError("--iterations must be at least 1");
  Json raw = LoadJsonFile(path);
  for (const std::string& s : sets) ApplySet(raw, s);
  const Manifest manifest = ResolveManifest(raw);
  const bool json = vm.count("json") > 0;

  std::unique_ptr<Algorithm> algorithm = BuildAlgorithm(manifest, seed);
  std::vector<Json> rows;
  Split sum;
  for (int i = 0; i < iterations; ++i) {
    const auto start = std::chrono::steady_clock::now();
    Json m = algorithm->Iterate();
    const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    m["time_total"] = total;
    sum.rollout += m.value("time_rollout", 0.0);
    sum.relabel += m.value("time_relabel", 0.0);
    sum.update += m.value("time_update", 0.0);
    sum.total += total;
    if (!json) {
      std::cout << fmt::format("iteration {:3d}: {:6d} rows  rollout {:7.3f} s  relabel {:7.3f} s  update {:7.3f} s  "
                               "total {:7.3f} s\n",
                               i, m.value("rows", 0), m.value("time_rollout", 0.0), m.value("time_relabel", 0.0),
                               m.value("time_update", 0.0), total);
    }
    rows.push_back(std::move(m));
  }
  const double n = iterations;
  if (json) {
    Json out = {{"manifest", path},
                {"algorithm", manifest.algorithm.name},
                {"env", manifest.env.name},
                {"iterations", iterations},
                {"mean", {{"rollout", sum.rollout / n}, {"relabel", sum.relabel / n}, {"update", sum.update / n},
                          {"total", sum.total / n}}},
                {"per_iteration", rows}};
    std::cout << out.dump(2) << "\n";
  } else {
    std::cout << fmt::format("mean over {} iterations: rollout {:.3f} s  relabel {:.3f} s  update {:.3f} s  total {:.3f} "
                             "s\n",
                             iterations, sum.rollout / n, sum.relabel / n, sum.update / n, sum.total / n);
  }
  return 0;
}

}  // namespace

OPTIONHER_REGISTER_COMMAND("bench learner", "time learner iterations, split into rollout / relabel / update",
                           RunBenchLearner);

}  // namespace optionher::oc
