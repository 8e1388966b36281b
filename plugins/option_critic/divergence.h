// Finite checks of the learner's state. Every loss, gradient and parameter vector the update
// produces goes through one of these; the first non-finite value stops the iteration with a
// DivergenceError before the runner can record metrics or checkpoint the broken state.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/errors.h"

namespace optionher::oc {

// Whether every value is finite (no NaN, no ±inf). One pass, vectorisable.
bool AllFinite(const float* values, std::size_t count);

// √Σ g² in float32, the precision of the shared Adam's g²: ∞ when the squares overflow it.
double GradientNorm(const float* grad, std::size_t count);

// What a learner knows about its iteration when a check fails: the readings so far (the largest
// intra-option log-std of the acting policy, the largest importance and PPO log-ratios once they
// are known) and the switch that avoids it, if the learner knows one.
struct DivergenceContext {
  int iteration = 0;
  std::vector<DivergenceReading> readings;
  std::string advice;

  // Sets the reading `key` (adds it the first time).
  void Note(const std::string& key, const std::string& label, double value);
};

// Throws DivergenceError(quantity) unless `value` is finite.
void CheckFinite(const DivergenceContext& context, double value, const std::string& quantity);
// Throws DivergenceError(quantity) unless every element is finite.
void CheckFinite(const DivergenceContext& context, const float* values, std::size_t count,
                 const std::string& quantity);
// Throws DivergenceError naming the first metric (`metric "loss_value"`) whose number, or an
// entry of whose array, is not finite: a metric is never written as a silent null.
void CheckMetricsFinite(const DivergenceContext& context, const nlohmann::json& metrics);

}  // namespace optionher::oc
