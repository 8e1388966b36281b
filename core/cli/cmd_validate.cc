// optionher validate MANIFEST [--set path=value ...] [--print]
#include <iostream>

#include <fmt/format.h>

#include "core/cli/command.h"
#include "core/cli/manifest_args.h"
#include "core/cli/options.h"
#include "core/manifest.h"
#include "core/runner.h"

namespace optionher {
namespace {

int RunValidate(const std::vector<std::string>& args) {
  po::options_description options("options");
  std::string path;
  std::vector<std::string> sets;
  options.add_options()("manifest", po::value(&path)->required(), "manifest file")(
      "set", po::value(&sets)->composing(), "override a parameter: path=value (repeatable)")(
      "print", "print the resolved manifest (every default filled in)");
  po::positional_options_description positional;
  positional.add("manifest", 1);
  po::variables_map vm;
  if (!ParseCommandLine(args, "optionher validate MANIFEST [--set path=value ...] [--print]", options, vm,
                        &positional)) {
    return 0;
  }
  const Json raw = LoadManifestWithOverrides(path, sets);
  const Manifest manifest = ResolveManifest(raw);
  const auto cells = ExpandSweep(raw);
  CheckCellsBuild(cells);  // the checks plugins make when they are built, e.g. substeps × dt
  if (vm.count("print")) {
    std::cout << manifest.ToJson().dump(2) << "\n";
  } else {
    std::cout << fmt::format("ok: '{}' — {} on {}, {} config(s) × {} seed(s) = {} run(s) of {} iterations\n",
                             manifest.name, manifest.algorithm.name, manifest.env.name, cells.size(),
                             manifest.run.seeds.size(), cells.size() * manifest.run.seeds.size(),
                             manifest.run.iterations);
  }
  return 0;
}

}  // namespace

OPTIONHER_REGISTER_COMMAND("validate", "check a manifest completely without running anything", RunValidate);

}  // namespace optionher
