// "Did you mean ...?" helpers for unknown names.
#pragma once

#include <string>
#include <vector>

namespace optionher {

// Levenshtein edit distance (case-insensitive).
int EditDistance(const std::string& a, const std::string& b);

// The candidate nearest to `name`, or "" when none is plausibly meant (distance too large).
std::string NearestName(const std::string& name, const std::vector<std::string>& candidates);

// " Did you mean 'x'?" or "" — ready to append to an error message.
std::string DidYouMean(const std::string& name, const std::vector<std::string>& candidates);

// "a, b, c" for error messages.
std::string JoinNames(const std::vector<std::string>& names);

}  // namespace optionher
