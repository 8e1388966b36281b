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

namespace {
std::vector<double> Slice3(const std::vector<double>& obs, int offset, const char* what, const std::string& env) {
  if (offset < 0 || offset + 3 > static_cast<int>(obs.size())) {
    throw std::logic_error(fmt::format("env '{}' has no {} in its observation", env, what));
  }
  return {obs[offset], obs[offset + 1], obs[offset + 2]};
}
}  // namespace

std::vector<double> GoalEnv::GripperPos(const std::vector<double>& observation) const {
  return Slice3(observation, spec().gripper_pos_offset, "gripper position", spec().name);
}
std::vector<double> GoalEnv::ObjectPos(const std::vector<double>& observation) const {
  return Slice3(observation, spec().object_pos_offset, "object position", spec().name);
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

VecGoalEnv::VecGoalEnv(std::vector<std::unique_ptr<GoalEnv>> envs) : envs_(std::move(envs)) {
  if (envs_.empty()) throw std::invalid_argument("VecGoalEnv needs at least one env");
  final_obs_.resize(envs_.size());
}

std::vector<GoalObs> VecGoalEnv::Reset(uint64_t seed) {
  std::vector<GoalObs> out;
  for (size_t i = 0; i < envs_.size(); ++i) out.push_back(envs_[i]->Reset(seed + i));
  return out;
}

std::vector<StepResult> VecGoalEnv::Step(const std::vector<double>& actions) {
  const int a = spec().action_dim;
  if (static_cast<int>(actions.size()) != size() * a) {
    throw UserError(fmt::format("VecGoalEnv: {} action values for {} envs × {} dims", actions.size(), size(), a));
  }
  // Validate every action first so a bad one leaves all envs untouched.
  for (int i = 0; i < size(); ++i) {
    CheckAction(std::vector<double>(actions.begin() + i * a, actions.begin() + (i + 1) * a), a, spec().name);
  }
  std::vector<StepResult> out;
  for (int i = 0; i < size(); ++i) {
    StepResult r = envs_[i]->Step(std::vector<double>(actions.begin() + i * a, actions.begin() + (i + 1) * a));
    if (r.terminated || r.truncated) {
      final_obs_[i] = r.obs;
      r.obs = envs_[i]->Reset();
    }
    out.push_back(std::move(r));
  }
  return out;
}

std::unique_ptr<GoalEnv> MakeEnv(const std::string& name, const nlohmann::json& params) {
  const auto& entry = Registry<GoalEnv>::Get().Find(name);
  return entry.factory(Params(ResolveParams(entry.info.schema, params, "env")));
}

}  // namespace optionher
