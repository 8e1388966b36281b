// CLI subcommands register themselves like plugins, so a plugin folder can add its own command
// (e.g. `oracle`, `bench env`) without editing the CLI's main().
//
//   OPTIONHER_REGISTER_COMMAND("bench env", "env steps per second with random actions", RunBenchEnv);
//
// A command receives the arguments after its name and returns the process exit code. It parses
// them with Boost.Program_options and must answer `--help`. UserError thrown from a command is
// printed as "error: ..." and exits with code 2.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace optionher {

struct Command {
  std::string name;     // one or two words: "run", "bench learner"
  std::string summary;  // one line for `optionher --help`
  std::function<int(const std::vector<std::string>& args)> run;
};

class CommandRegistry {
 public:
  static CommandRegistry& Get();
  void Add(Command command);  // throws std::logic_error on a duplicate name
  // Longest registered name matching the first one or two words of `argv`, or nullptr.
  const Command* Match(const std::vector<std::string>& words, size_t* consumed) const;
  const std::vector<Command>& commands() const { return commands_; }

 private:
  std::vector<Command> commands_;
};

struct CommandRegistrar {
  CommandRegistrar(std::string name, std::string summary, std::function<int(const std::vector<std::string>&)> run) {
    CommandRegistry::Get().Add(Command{std::move(name), std::move(summary), std::move(run)});
  }
};

}  // namespace optionher

#define OPTIONHER_CMD_CONCAT_INNER(a, b) a##b
#define OPTIONHER_CMD_CONCAT(a, b) OPTIONHER_CMD_CONCAT_INNER(a, b)
#define OPTIONHER_REGISTER_COMMAND(name, summary, fn) \
  static const ::optionher::CommandRegistrar OPTIONHER_CMD_CONCAT(optionher_command_, __COUNTER__)(name, summary, fn)
