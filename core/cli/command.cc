#include "core/cli/command.h"

#include <stdexcept>

namespace optionher {

CommandRegistry& CommandRegistry::Get() {
  static CommandRegistry registry;
  return registry;
}

void CommandRegistry::Add(Command command) {
  for (const auto& c : commands_) {
    if (c.name == command.name) throw std::logic_error("duplicate command '" + command.name + "'");
  }
  commands_.push_back(std::move(command));
}

const Command* CommandRegistry::Match(const std::vector<std::string>& words, size_t* consumed) const {
  const Command* best = nullptr;
  for (const auto& c : commands_) {
    const bool two_words = c.name.find(' ') != std::string::npos;
    if (two_words && words.size() >= 2 && c.name == words[0] + " " + words[1]) {
      *consumed = 2;
      return &c;
    }
    if (!two_words && !words.empty() && c.name == words[0]) best = &c;
  }
  if (best) *consumed = 1;
  return best;
}

}  // namespace optionher
