#include "envs/bit_flipping/bit_flipping.h"

#include <array>
#include <memory>
#include <stdexcept>
#include <string>

#include "core/errors.h"
#include "core/registry.h"

namespace optionher {

namespace {
constexpr const char* kName = "BitFlipping";
}  // namespace

Schema BitFlipping::ParamSchema() {
  return {
      Range(IntParam("n", 8, "number of bits"), 1, 64),
      Range(IntParam("max_episode_steps", 0, "steps before truncation; 0 means n (enough to flip every bit)"), 0,
            100000),
  };
}

BitFlipping::BitFlipping(const Params& params) {
  const int n = static_cast<int>(params.Int("n"));
  const int steps = static_cast<int>(params.Int("max_episode_steps"));
  spec_.name = kName;
  spec_.obs_dim = n;
  spec_.goal_dim = n;
  spec_.action_dim = n;
  spec_.max_episode_steps = steps > 0 ? steps : n;
  spec_.has_object = false;
  // Distinct bit vectors are at least 1 apart, so 0.5 means an exact match.
  spec_.distance_threshold = 0.5;
  spec_.paper_success_threshold = 0.5;
  spec_.gripper_pos_offset = -1;
  spec_.object_pos_offset = -1;
  spec_.object_rel_pos_offset = -1;
  bits_.assign(n, 0.0);
  goal_.assign(n, 0.0);
}

GoalObs BitFlipping::Observe() const { return {bits_, bits_, goal_}; }

GoalObs BitFlipping::Reset(std::optional<uint64_t> seed) {
  if (seed) rng_ = Rng::Stream(*seed, "BitFlipping.reset");
  for (double& b : bits_) b = static_cast<double>(rng_.UniformInt(0, 2));
  // A goal equal to the start would make an episode that is over before it begins.
  do {
    for (double& g : goal_) g = static_cast<double>(rng_.UniformInt(0, 2));
  } while (goal_ == bits_);
  steps_ = 0;
  started_ = true;
  over_ = false;
  return Observe();
}

StepResult BitFlipping::Step(const std::vector<double>& action) {
  CheckAction(action, spec_.action_dim, kName);
  if (!started_) throw UserError("BitFlipping: Step before Reset");
  if (over_) throw UserError("BitFlipping: Step after the episode ended; call Reset");
  int flip = 0;
  for (int i = 1; i < spec_.action_dim; ++i) {
    if (action[i] > action[flip]) flip = i;
  }
  bits_[flip] = 1.0 - bits_[flip];
  ++steps_;

  StepResult result;
  result.obs = Observe();
  ComputeReward(bits_.data(), goal_.data(), 1, &result.reward);
  result.is_success = result.reward == 0.0;
  result.terminated = result.is_success;
  result.truncated = !result.terminated && steps_ >= spec_.max_episode_steps;
  over_ = result.terminated || result.truncated;
  return result;
}

nlohmann::json BitFlipping::Snapshot() const {
  return {{"bits", bits_}, {"goal", goal_}, {"steps", steps_}, {"started", started_}, {"over", over_},
          {"rng", RngToJson(rng_)}};
}

void BitFlipping::Restore(const nlohmann::json& snapshot) {
  const auto corrupt = [](const std::string& why) { throw UserError(std::string(kName) + ": bad snapshot: " + why); };
  const auto bits = [&](const char* key) {
    if (!snapshot.contains(key) || !snapshot[key].is_array() || snapshot[key].size() != bits_.size()) {
      corrupt(std::string("'") + key + "' must hold " + std::to_string(bits_.size()) + " bits");
    }
    std::vector<double> out;
    for (const auto& b : snapshot[key]) {
      if (!b.is_number() || (b.get<double>() != 0.0 && b.get<double>() != 1.0)) corrupt(std::string(key) + " not 0/1");
      out.push_back(b.get<double>());
    }
    return out;
  };
  if (!snapshot.is_object()) corrupt("not an object");
  std::vector<double> new_bits = bits("bits");
  std::vector<double> new_goal = bits("goal");
  if (!snapshot.contains("steps") || !snapshot["steps"].is_number_integer() || snapshot["steps"].get<int>() < 0 ||
      snapshot["steps"].get<int>() > spec_.max_episode_steps) {
    corrupt("'steps' out of range");
  }
  for (const char* key : {"started", "over"}) {
    if (!snapshot.contains(key) || !snapshot[key].is_boolean()) corrupt(std::string("'") + key + "' missing");
  }
  if (!snapshot.contains("rng")) corrupt("'rng' missing");
  Rng rng = RngFromJson(snapshot["rng"], std::string(kName) + ": bad snapshot: 'rng'");
  bits_ = std::move(new_bits);
  goal_ = std::move(new_goal);
  steps_ = snapshot["steps"].get<int>();
  started_ = snapshot["started"].get<bool>();
  over_ = snapshot["over"].get<bool>();
  rng_ = rng;
}

OPTIONHER_REGISTER(GoalEnv,
                   PluginInfo{"env", kName, "n-bit flipping: reach a goal bit string by flipping one bit per step",
                              BitFlipping::ParamSchema()},
                   [](const Params& params) -> std::unique_ptr<GoalEnv> { return std::make_unique<BitFlipping>(params); });

}  // namespace optionher
