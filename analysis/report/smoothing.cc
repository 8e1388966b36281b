#include "analysis/report/smoothing.h"

#include <algorithm>
#include <stdexcept>

namespace optionher::report {

std::vector<double> TrailingMean(const std::vector<double>& values, int window) {
  if (window < 1) throw std::invalid_argument("TrailingMean: window must be >= 1");
  std::vector<double> out(values.size());
  for (size_t i = 0; i < values.size(); ++i) {
    const size_t first = i + 1 >= static_cast<size_t>(window) ? i + 1 - static_cast<size_t>(window) : 0;
    double sum = 0.0;
    for (size_t j = first; j <= i; ++j) sum += values[j];
    out[i] = sum / static_cast<double>(i + 1 - first);
  }
  return out;
}

double FinalValue(const std::vector<double>& values, int window) {
  if (values.empty()) throw std::invalid_argument("FinalValue of an empty series");
  if (window < 1) throw std::invalid_argument("FinalValue: window must be >= 1");
  // The same sum, in the same order, as TrailingMean's last point.
  const size_t n = std::min(values.size(), static_cast<size_t>(window));
  double sum = 0.0;
  for (size_t i = values.size() - n; i < values.size(); ++i) sum += values[i];
  return sum / static_cast<double>(n);
}

}  // namespace optionher::report
