// One recorded Fetch episode: the gripper, fingers, object and goal at every step, for people to
// look at (analysis/plot_rollout.py draws it) and for the cross-process determinism test.
#pragma once

#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "envs/fetch/fetch_env.h"

namespace optionher::fetch {

// policy: "oracle" (the task's scripted controller) or "random" (uniform actions in [-1, 1],
// drawn from the seed). The env is reset with `seed`.
nlohmann::json RecordRollout(FetchEnv& env, const std::string& policy, uint64_t seed);

// FNV-1a over the bytes of every observation value of an episode, as 16 hex digits: equal
// digests mean bitwise-equal observation sequences.
class ObservationDigest {
 public:
  void Add(const GoalObs& obs);
  std::string Hex() const;

 private:
  void AddValues(const std::vector<double>& values);
  uint64_t hash_ = 0xcbf29ce484222325ULL;
};

}  // namespace optionher::fetch
