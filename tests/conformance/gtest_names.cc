#include "tests/conformance/gtest_names.h"

#include <cctype>
#include <set>

namespace optionher::conformance {

std::vector<std::string> GtestNames(const std::vector<std::string>& labels) {
  std::vector<std::string> names;
  std::set<std::string> taken;
  for (const std::string& label : labels) {
    std::string base = label.empty() ? "_" : label;
    for (char& c : base) {
      if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    }
    std::string name = base;
    for (int copy = 2; !taken.insert(name).second; ++copy) name = base + "_" + std::to_string(copy);
    names.push_back(name);
  }
  return names;
}

}  // namespace optionher::conformance
