#include "plugins/option_critic/diagnostics.h"

#include <vector>

namespace optionher::oc {

namespace {

double Share(int part, int whole) { return static_cast<double>(part) / whole; }

std::vector<double> Slice(const std::vector<float>& v, int offset, int count) {
  return std::vector<double>(v.begin() + offset, v.begin() + offset + count);
}

}  // namespace

void AddRolloutDiagnostics(const EnvSpec& spec, const RolloutResult& rollout, nlohmann::json* metrics) {
  const RolloutDiagnostics& d = rollout.diagnostics;
  nlohmann::json& m = *metrics;
  if (d.object_steps > 0) {
    m["object_hit_rate"] = Share(d.object_hits, d.object_steps);
    m["gripper_object_distance"] = d.gripper_object_distance / d.object_steps;
  }
  const int episodes = static_cast<int>(rollout.episodes.size());
  if (spec.has_object && episodes > 0) {
    m["object_displacement"] = d.object_displacement / episodes;
    m["success_unmoved"] = Share(d.unmoved_successes, episodes);
  }
  const HindsightCounts& h = rollout.hindsight;
  if (h.pieces_offered > 0) m["filter_pass_rate"] = Share(h.pieces_relabelled, h.pieces_offered);
  if (h.rows > 0) {
    m["her_reward_zero"] = Share(h.reward_zero, h.rows);
    m["her_goal_reward_zero"] = Share(h.goal_reward_zero, h.rows);
    if (spec.has_object) m["her_object_reward_zero"] = Share(h.object_reward_zero, h.rows);
  }
}

void AddNormaliserDiagnostics(const EnvSpec& spec, const RunningNormaliser& normaliser, nlohmann::json* metrics) {
  const int desired = spec.obs_dim, achieved = spec.obs_dim + spec.goal_dim, g = spec.goal_dim;
  nlohmann::json& m = *metrics;
  m["norm_desired_mean"] = Slice(normaliser.mean(), desired, g);
  m["norm_desired_std"] = Slice(normaliser.std(), desired, g);
  m["norm_achieved_mean"] = Slice(normaliser.mean(), achieved, g);
  m["norm_achieved_std"] = Slice(normaliser.std(), achieved, g);
}

}  // namespace optionher::oc
