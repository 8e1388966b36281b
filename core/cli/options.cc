#include "core/cli/options.h"

#include <iostream>

#include "core/errors.h"

namespace optionher {

bool ParseCommandLine(const std::vector<std::string>& args, const std::string& usage_line,
                      po::options_description& options, po::variables_map& vm,
                      const po::positional_options_description* positional) {
  options.add_options()("help,h", "show this help");
  try {
    po::command_line_parser parser(args);
    parser.options(options);
    if (positional) parser.positional(*positional);
    po::store(parser.run(), vm);
    if (vm.count("help")) {
      std::cout << "usage: " << usage_line << "\n\n" << options << "\n";
      return false;
    }
    po::notify(vm);
  } catch (const po::error& e) {
    throw UserError(std::string(e.what()) + " (usage: " + usage_line + "; see --help)");
  }
  return true;
}

}  // namespace optionher
