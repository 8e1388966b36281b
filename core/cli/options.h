// Boost.Program_options glue shared by every subcommand.
#pragma once

#include <string>
#include <vector>

#include <boost/program_options.hpp>

namespace optionher {

namespace po = boost::program_options;

// Parses `args` against `options` (and optional positionals). Returns false when `--help` was
// given: usage (`usage_line` + options) has then been printed to stdout and the command should
// return 0. Throws UserError on unknown options, missing values or bad types.
bool ParseCommandLine(const std::vector<std::string>& args, const std::string& usage_line,
                      po::options_description& options, po::variables_map& vm,
                      const po::positional_options_description* positional = nullptr);

}  // namespace optionher
