// optionher run MANIFEST [--out DIR] [--seed N] [--set path=value ...] [--resume]
#include <cstdlib>
#include <iostream>

#include <fmt/format.h>

#include "core/cli/command.h"
#include "core/cli/manifest_args.h"
#include "core/cli/options.h"
#include "core/errors.h"
#include "core/executor.h"
#include "core/runner.h"

namespace optionher {
namespace {

int RunRun(const std::vector<std::string>& args) {
  po::options_description options("options");
  std::string path, out;
  std::vector<std::string> sets;
  long long seed = -1;
  options.add_options()("manifest", po::value(&path)->required(), "manifest file")(
      "out", po::value(&out), "results folder (default: the manifest's run.output); each seed runs in <out>/seed_<s>")(
      "seed", po::value(&seed), "run only this seed (default: every seed in run.seeds, one after another)")(
      "set", po::value(&sets)->composing(), "override a parameter: path=value (repeatable)")(
      "resume", "continue an unfinished run from its last checkpoint")("no-progress", "no progress line");
  po::positional_options_description positional;
  positional.add("manifest", 1);
  po::variables_map vm;
  if (!ParseCommandLine(args,
                        "optionher run MANIFEST [--out DIR] [--seed N] [--set path=value ...] [--resume]",
                        options, vm, &positional)) {
    return 0;
  }
  const Json raw = LoadManifestWithOverrides(path, sets);
  const Manifest manifest = ResolveManifest(raw);
  if (!manifest.sweep.empty()) {
    throw UserError("'" + path + "' defines a sweep; run it with 'optionher sweep " + path +
                    "' (or remove the \"sweep\" block to run the base configuration)");
  }
  if (vm.count("seed") && seed < 0) throw UserError("--seed must be >= 0");
  const std::vector<long long> seeds = vm.count("seed") ? std::vector<long long>{seed} : manifest.run.seeds;
  const std::string root = out.empty() ? manifest.run.output : out;
  std::vector<std::string> requested_changes;
  for (const std::string& set : sets) requested_changes.push_back(set.substr(0, set.find('=')));
  InstallStopHandlers();
  int exit_code = 0;
  for (const long long s : seeds) {
    RunOptions run_options;
    run_options.out_dir = fmt::format("{}/seed_{}", root, s);
    run_options.seed = s;
    run_options.resume = vm.count("resume") > 0;
    run_options.show_progress = vm.count("no-progress") == 0;
    run_options.requested_changes = requested_changes;
    run_options.started_by_sweep = std::getenv(kSweepCellVariable) != nullptr;
    std::cerr << fmt::format("{}: {} on {}, seed {}, {} iterations -> {}\n", manifest.name, manifest.algorithm.name,
                             manifest.env.name, s, manifest.run.iterations, run_options.out_dir);
    const RunOutcome outcome = RunExperiment(manifest, run_options);
    const auto& summary = outcome.summary;
    if (outcome.diverged) {
      // The message names the iteration, the quantity, the largest log-ratio and the switch.
      const Json& d = summary["divergence"];
      std::cerr << "error: " << d.value("message", std::string("the run diverged")) << "\n";
      std::cerr << (d["resume_from"].is_number()
                        ? fmt::format("the last finite checkpoint is at iteration {}: continue from it with a changed "
                                      "switch: optionher run {} --out {} --seed {} --resume --set algorithm.<switch>=...\n",
                                      d["resume_from"].get<long long>(), path, root, s)
                        : fmt::format("no checkpoint was written before it; --resume --set algorithm.<switch>=... "
                                      "starts it again with the change\n"));
      std::cout << fmt::format("results: {} (diverged at iteration {}{})\n", run_options.out_dir,
                               d.value("iteration", 0LL), outcome.already_done ? ", recorded earlier" : "");
      exit_code = kExitDiverged;
      continue;
    }
    std::string result = outcome.already_done ? "already complete" : "done";
    if (summary.contains("success_paper_window20")) {
      result += fmt::format(", final success (window 20) {:.3f}", summary["success_paper_window20"].get<double>());
    }
    std::cout << fmt::format("results: {} ({})\n", run_options.out_dir, result);
  }
  return exit_code;
}

}  // namespace

OPTIONHER_REGISTER_COMMAND("run", "train one manifest (every seed, or --seed N) and write its results", RunRun);

}  // namespace optionher
