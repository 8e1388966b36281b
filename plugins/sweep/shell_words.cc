#include "plugins/sweep/shell_words.h"

namespace optionher {

std::string ShellQuote(const std::string& word) {
  // '=' is plain in any word but the first, where it would make an assignment: ShellCommandLine
  // quotes a first word holding one.
  static const std::string kPlain =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_@%+=:,./-";
  if (!word.empty() && word.find_first_not_of(kPlain) == std::string::npos) return word;
  std::string quoted = "'";
  for (const char c : word) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

std::string ShellCommandLine(const std::vector<std::string>& argv) {
  std::string line;
  for (size_t i = 0; i < argv.size(); ++i) {
    std::string word = ShellQuote(argv[i]);
    if (i == 0 && word == argv[i] && word.find('=') != std::string::npos) word = "'" + word + "'";
    line += (i > 0 ? " " : "") + word;
  }
  return line;
}

std::string JobShellLine(const CellJob& job) {
  return ShellCommandLine(job.command) + " >>" + ShellQuote(job.stdout_path) + " 2>>" +
         ShellQuote(job.stderr_path);
}

}  // namespace optionher
