// Names for parameterised GoogleTest cases made from plugin names. GoogleTest aborts the whole test
// binary on a parameter name that is not made of letters, digits and '_' (a plugin called
// "Point-Mass") or on two equal names, so every label goes through here.
#pragma once

#include <string>
#include <vector>

namespace optionher::conformance {

// One valid, distinct GoogleTest name per label, in order: characters other than letters and
// digits become '_', and a name met before gets "_2", "_3", ... appended.
std::vector<std::string> GtestNames(const std::vector<std::string>& labels);

}  // namespace optionher::conformance
