#include "core/goal_env.h"

#include <cmath>

#include <fmt/format.h>

#include "core/errors.h"
#include "core/registry.h"

namespace optionher {

double GoalDistance(const double* a, const double* b, int dim) {
  double s = 0.0;
  for (int i = 0; i < dim; ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(s);
}

double SparseReward(const double* achieved, const double* desired, int dim, double threshold) {
  return GoalDistance(achieved, desired, dim) > threshold ? -1.0 : 0.0;
}

void GoalEnv::ComputeReward(const double* achieved, const double* desired, int n, double* out) const {
  const int g = spec().goal_dim;
  for (int i = 0; i < n; ++i) out[i] = SparseReward(achieved + i * g, desired + i * g, g, spec().distance_threshold);
}

void CheckAction(const std::vector<double>& action, int dim, const std::string& env_name) {
  if (static_cast<int>(action.size()) != dim) {
    throw UserError(fmt::format("{}: action has {} entries, expected {}", env_name, action.size(), dim));
  }
  for (size_t i = 0; i < action.size(); ++i) {
    if (!std::isfinite(action[i])) {
      throw UserError(fmt::format("{}: action[{}] is {} (NaN/Inf actions are rejected; the env is unchanged)",
                                  env_name, i, action[i]));
    }
  }
}

std::unique_ptr<GoalEnv> MakeEnv(const std::string& name, const nlohmann::json& params) {
  const auto& entry = Registry<GoalEnv>::Get().Find(name);
  return entry.factory(Params(ResolveParams(entry.info.schema, params, "env")));
}

}  // namespace optionher
