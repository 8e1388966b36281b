#include "plugins/option_critic/divergence.h"

#include <cmath>

#include "core/errors.h"

namespace optionher::oc {

bool AllFinite(const float* values, std::size_t count) {
  // x − x is 0 for a finite x and NaN for NaN and ±inf; one comparison of the sum answers for all.
  float sum = 0.0f;
  for (std::size_t i = 0; i < count; ++i) sum += values[i] - values[i];
  return sum == 0.0f;
}

double GradientNorm(const float* grad, std::size_t count) {
  double sum = 0.0;
  for (std::size_t i = 0; i < count; ++i) sum += static_cast<double>(grad[i]) * grad[i];
  return std::sqrt(sum);
}

namespace {

[[noreturn]] void Throw(const DivergenceContext& context, const std::string& quantity) {
  throw DivergenceError(context.iteration, quantity, context.max_log_ratio, context.advice);
}

bool NumberFinite(const nlohmann::json& v) { return !v.is_number_float() || std::isfinite(v.get<double>()); }

}  // namespace

void CheckFinite(const DivergenceContext& context, double value, const std::string& quantity) {
  if (!std::isfinite(value)) Throw(context, quantity);
}

void CheckFinite(const DivergenceContext& context, const float* values, std::size_t count,
                 const std::string& quantity) {
  if (!AllFinite(values, count)) Throw(context, quantity);
}

void CheckMetricsFinite(const DivergenceContext& context, const nlohmann::json& metrics) {
  for (const auto& [key, value] : metrics.items()) {
    bool finite = NumberFinite(value);
    if (value.is_array()) {
      for (const auto& entry : value) finite = finite && NumberFinite(entry);
    }
    if (!finite) Throw(context, "metric \"" + key + "\"");
  }
}

}  // namespace optionher::oc
