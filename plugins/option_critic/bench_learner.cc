// optionher bench learner MANIFEST [--iterations N] [--seed S] [--set path=value ...] [--backend NAME ...]
//                                  [--json]
//
// Builds the learner a manifest describes and times whole iterations, split into rollout (env
// steps and acting), relabel (hindsight wrappers) and update (everything after the rollout), and
// the PPO minibatch step. A learner with a `backend` parameter is timed once per backend (every
// choice of its schema unless --backend names some), each from a fresh build with the same seed,
// and the table ends with each backend's time over the first's.
#include <chrono>
#include <iostream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/algorithm.h"
#include "core/cli/command.h"
#include "core/cli/options.h"
#include "core/errors.h"
#include "core/manifest.h"
#include "core/registry.h"
#include "core/runner.h"

namespace optionher::oc {
namespace {

struct Split {
  double rollout = 0, relabel = 0, update = 0, ppo = 0, total = 0;
  long long ppo_steps = 0;

  // Seconds of the PPO phase (datasets, log π_old, every minibatch's loss, gradient and Adam
  // step) per minibatch step; 0 without any.
  double PerMinibatchStep() const { return ppo_steps > 0 ? ppo / static_cast<double>(ppo_steps) : 0.0; }
};

// The choices of the algorithm's `backend` parameter; empty if it has none.
std::vector<std::string> BackendChoices(const std::string& algorithm) {
  for (const ParamSpec& spec : Registry<Algorithm>::Get().Find(algorithm).info.schema) {
    if (spec.name == "backend") return spec.choices;
  }
  return {};
}

struct BackendRun {
  std::string backend;  // "" when the learner has no backend parameter
  Split mean;
  std::vector<Json> per_iteration;
};

BackendRun Time(Json raw, const std::string& backend, int iterations, long long seed, bool print) {
  if (!backend.empty()) SetPath(raw, "algorithm.backend", backend);
  const Manifest manifest = ResolveManifest(raw);
  std::unique_ptr<Algorithm> algorithm = BuildAlgorithm(manifest, seed);
  BackendRun run{backend, {}, {}};
  Split& sum = run.mean;
  if (print && !backend.empty()) std::cout << "backend " << backend << ":\n";
  for (int i = 0; i < iterations; ++i) {
    const auto start = std::chrono::steady_clock::now();
    Json m = algorithm->Iterate();
    const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    m["time_total"] = total;
    sum.rollout += m.value("time_rollout", 0.0);
    sum.relabel += m.value("time_relabel", 0.0);
    sum.update += m.value("time_update", 0.0);
    sum.ppo += m.value("time_ppo", 0.0);
    sum.ppo_steps += m.value("ppo_steps", 0LL);
    sum.total += total;
    if (print) {
      std::cout << fmt::format("iteration {:3d}: {:6d} rows  rollout {:7.3f} s  relabel {:7.3f} s  update {:7.3f} s  "
                               "total {:7.3f} s\n",
                               i, m.value("rows", 0), m.value("time_rollout", 0.0), m.value("time_relabel", 0.0),
                               m.value("time_update", 0.0), total);
    }
    run.per_iteration.push_back(std::move(m));
  }
  const double n = iterations;
  sum.rollout /= n;
  sum.relabel /= n;
  sum.update /= n;
  sum.total /= n;
  // ppo and ppo_steps stay sums: their ratio is the time per minibatch step.
  if (print) {
    std::cout << fmt::format("mean over {} iterations: rollout {:.3f} s  relabel {:.3f} s  update {:.3f} s  "
                             "total {:.3f} s  PPO minibatch step {:.3f} ms\n",
                             iterations, sum.rollout, sum.relabel, sum.update, sum.total,
                             1e3 * sum.PerMinibatchStep());
  }
  return run;
}

double Ratio(double a, double b) { return b > 0 ? a / b : 0.0; }

int RunBenchLearner(const std::vector<std::string>& args) {
  po::options_description options("options");
  std::string path;
  std::vector<std::string> sets, backends;
  int iterations = 3;
  long long seed = 0;
  options.add_options()("manifest", po::value(&path)->required(), "manifest file")(
      "iterations", po::value(&iterations)->default_value(3), "iterations to time")(
      "seed", po::value(&seed)->default_value(0), "run seed")(
      "set", po::value(&sets)->composing(), "override a parameter: path=value (repeatable)")(
      "backend", po::value(&backends)->composing(),
      "time only this value of algorithm.backend (repeatable; default: every choice)")(
      "json", "print one JSON object instead of a table");
  po::positional_options_description positional;
  positional.add("manifest", 1);
  po::variables_map vm;
  if (!ParseCommandLine(args,
                        "optionher bench learner MANIFEST [--iterations N] [--seed S] [--set path=value ...] "
                        "[--backend NAME ...] [--json]",
                        options, vm, &positional)) {
    return 0;
  }
  if (iterations < 1) throw UserError("--iterations must be at least 1");
  Json raw = LoadJsonFile(path);
  for (const std::string& s : sets) ApplySet(raw, s);
  const Manifest manifest = ResolveManifest(raw);
  const bool json = vm.count("json") > 0;
  const std::vector<std::string> choices = BackendChoices(manifest.algorithm.name);
  if (!backends.empty() && choices.empty()) {
    throw UserError(fmt::format("--backend: algorithm '{}' has no backend parameter", manifest.algorithm.name));
  }
  if (backends.empty()) backends = choices.empty() ? std::vector<std::string>{""} : choices;
  for (const std::string& b : backends) {
    if (b.empty()) continue;
    // Checked against the schema before any timing, so a bad name is reported with the choices.
    Json with_backend = raw;
    SetPath(with_backend, "algorithm.backend", b);
    ResolveManifest(with_backend);
  }

  std::vector<BackendRun> runs;
  for (const std::string& b : backends) runs.push_back(Time(raw, b, iterations, seed, !json));
  const Split& base = runs.front().mean;

  if (json) {
    Json out = {{"manifest", path},
                {"algorithm", manifest.algorithm.name},
                {"env", manifest.env.name},
                {"iterations", iterations},
                {"backends", Json::array()}};
    for (const BackendRun& r : runs) {
      const Split& s = r.mean;
      out["backends"].push_back(
          {{"backend", r.backend},
           {"mean", {{"rollout", s.rollout}, {"relabel", s.relabel}, {"update", s.update}, {"total", s.total}}},
           {"ppo_minibatch_step", s.PerMinibatchStep()},
           {"ppo_steps", s.ppo_steps},
           {"ratio", {{"update", Ratio(s.update, base.update)},
                      {"total", Ratio(s.total, base.total)},
                      {"ppo_minibatch_step", Ratio(s.PerMinibatchStep(), base.PerMinibatchStep())}}},
           {"per_iteration", r.per_iteration}});
    }
    std::cout << out.dump(2) << "\n";
  } else if (runs.size() > 1) {
    std::cout << fmt::format("\n{:<8} {:>12} {:>12} {:>16}   (ratio to {})\n", "backend", "iteration", "update",
                             "minibatch step", runs.front().backend);
    for (const BackendRun& r : runs) {
      const Split& s = r.mean;
      std::cout << fmt::format("{:<8} {:>10.3f} s {:>10.3f} s {:>13.3f} ms   {:.2f}x / {:.2f}x / {:.2f}x\n", r.backend,
                               s.total, s.update, 1e3 * s.PerMinibatchStep(), Ratio(s.total, base.total),
                               Ratio(s.update, base.update), Ratio(s.PerMinibatchStep(), base.PerMinibatchStep()));
    }
  }
  return 0;
}

}  // namespace

OPTIONHER_REGISTER_COMMAND("bench learner",
                           "time learner iterations, split into rollout / relabel / update, on every update backend",
                           RunBenchLearner);

}  // namespace optionher::oc
