// optionher: list plugins, validate manifests, run experiments and the commands plugins add.
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "core/blas_check.h"
#include "core/cli/command.h"
#include "core/errors.h"
#include "core/provenance.h"
#include "core/runner.h"
#include "core/suggest.h"

namespace {

void PrintUsage() {
  std::cout << "usage: optionher <command> [options]    (optionher <command> --help for details)\n\ncommands:\n";
  auto commands = optionher::CommandRegistry::Get().commands();
  std::sort(commands.begin(), commands.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  for (const auto& c : commands) std::cout << fmt::format("  {:<15} {}\n", c.name, c.summary);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    PrintUsage();
    return args.empty() ? 2 : 0;
  }
  if (args[0] == "--version") {
    std::cout << "optionher " << optionher::CodeVersion() << "\n";
    return 0;
  }
  optionher::WarnIfSlowBlas();
  size_t consumed = 0;
  const auto* command = optionher::CommandRegistry::Get().Match(args, &consumed);
  if (!command) {
    // A command group such as `bench`: list its subcommands.
    std::string group;
    for (const auto& c : optionher::CommandRegistry::Get().commands()) {
      if (c.name.rfind(args[0] + " ", 0) == 0) group += fmt::format("  {:<15} {}\n", c.name, c.summary);
    }
    if (!group.empty()) {
      std::cerr << "usage: optionher " << args[0] << " <subcommand> [options]\n\n" << group;
      return args.size() > 1 && args[1] != "--help" && args[1] != "-h" ? 2 : 0;
    }
    std::vector<std::string> names;
    for (const auto& c : optionher::CommandRegistry::Get().commands()) names.push_back(c.name);
    std::cerr << "error: unknown command '" << args[0] << "'." << optionher::DidYouMean(args[0], names)
              << " Run 'optionher --help' for the list.\n";
    return 2;
  }
  try {
    return command->run(std::vector<std::string>(args.begin() + consumed, args.end()));
  } catch (const optionher::RunInterrupted& e) {
    std::cerr << e.what() << "\n";
    return 130;
  } catch (const optionher::UserError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "internal error: " << e.what() << "\n";
    return 1;
  }
}
