#include "tests/core/test_plugins.h"

#include <algorithm>

#include "core/atomic_file.h"
#include "core/errors.h"
#include "core/registry.h"

namespace optionher::testing {

LineEnv::LineEnv(const Params& params) {
  spec_.name = "test_line";
  spec_.obs_dim = 1;
  spec_.goal_dim = 1;
  spec_.action_dim = 1;
  spec_.max_episode_steps = static_cast<int>(params.Int("steps"));
  spec_.distance_threshold = 0.05;
  spec_.paper_success_threshold = 0.07;
}

GoalObs LineEnv::Obs() const { return {{x_}, {x_}, {goal_}}; }

GoalObs LineEnv::Reset(std::optional<uint64_t> seed) {
  if (seed) rng_.Seed(*seed);
  x_ = 0.0;
  goal_ = rng_.Uniform(-1.0, 1.0);
  steps_ = 0;
  return Obs();
}

StepResult LineEnv::Step(const std::vector<double>& action) {
  CheckAction(action, 1, spec_.name);
  x_ += 0.1 * std::clamp(action[0], -1.0, 1.0);
  ++steps_;
  StepResult r;
  r.obs = Obs();
  r.reward = SparseReward(&x_, &goal_, 1, spec_.distance_threshold);
  r.is_success = std::abs(x_ - goal_) < spec_.distance_threshold;
  r.truncated = steps_ >= spec_.max_episode_steps;
  return r;
}

nlohmann::json LineEnv::Snapshot() const {
  return {{"rng", rng_.State()}, {"x", x_}, {"goal", goal_}, {"steps", steps_}};
}

void LineEnv::Restore(const nlohmann::json& s) {
  rng_.SetState(s["rng"].get<std::array<uint64_t, 6>>());
  x_ = s["x"];
  goal_ = s["goal"];
  steps_ = s["steps"];
}

namespace {

// Moves toward the goal with noise; its "learning" is a gain that grows each iteration, so
// metrics change over iterations and a wrong resume shows up in the numbers.
class Walker : public Algorithm {
 public:
  Walker(const Params& params, AlgorithmContext ctx)
      : ctx_(std::move(ctx)), horizon_(params.Int("horizon")), env_(ctx_.make_env()),
        rng_(Rng::Stream(ctx_.seed, "walker")) {
    obs_ = env_->Reset(ctx_.seed);
  }
  nlohmann::json Iterate() override {
    int episodes = 0, successes = 0;
    for (long long t = 0; t < horizon_; ++t) {
      const double direction = obs_.desired_goal[0] > obs_.achieved_goal[0] ? 1.0 : -1.0;
      const StepResult r = env_->Step({gain_ * direction + 0.3 * rng_.Normal()});
      ++steps_;
      if (r.truncated) {
        ++episodes;
        successes += std::abs(r.obs.achieved_goal[0] - r.obs.desired_goal[0]) <= 0.07;
        obs_ = env_->Reset();
      } else {
        obs_ = r.obs;
      }
    }
    gain_ = std::min(1.0, gain_ + 0.1);
    ++iterations_;
    return {{"success_paper", episodes ? static_cast<double>(successes) / episodes : 0.0},
            {"option_usage", {0.5, 0.5}},
            {"episodes", episodes},
            {"time_update", 0.001 * iterations_}};
  }
  int iterations_done() const override { return iterations_; }
  long long env_steps() const override { return steps_; }
  void Save(const std::string& dir) const override {
    const nlohmann::json s = {{"it", iterations_}, {"steps", steps_}, {"gain", gain_}, {"rng", rng_.State()},
                              {"env", env_->Snapshot()}, {"obs", {obs_.achieved_goal[0], obs_.desired_goal[0]}}};
    WriteFileAtomic(dir + "/walker.json", s.dump());
  }
  void Load(const std::string& dir) override {
    const auto s = nlohmann::json::parse(ReadFile(dir + "/walker.json"), nullptr, false);
    if (s.is_discarded()) throw UserError("corrupt checkpoint in " + dir);
    iterations_ = s["it"];
    steps_ = s["steps"];
    gain_ = s["gain"];
    rng_.SetState(s["rng"].get<std::array<uint64_t, 6>>());
    env_->Restore(s["env"]);
    obs_ = {{s["obs"][0]}, {s["obs"][0]}, {s["obs"][1]}};
  }

 private:
  AlgorithmContext ctx_;
  long long horizon_;
  std::unique_ptr<GoalEnv> env_;
  Rng rng_;
  GoalObs obs_;
  double gain_ = 0.2;
  int iterations_ = 0;
  long long steps_ = 0;
};

}  // namespace

OPTIONHER_REGISTER(GoalEnv,
                   PluginInfo{"env", "test_line", "a point on a line (tests only)",
                              {Range(IntParam("steps", 20, "episode length"), 1, 1000)}},
                   [](const Params& p) { return std::make_unique<LineEnv>(p); });

OPTIONHER_REGISTER(Algorithm,
                   PluginInfo{"algorithm", "test_walker", "noisy walk toward the goal (tests only)",
                              {Range(IntParam("horizon", 100, "steps per iteration"), 1, std::nullopt),
                               Range(IntParam("options", 2, "unused; a sweepable knob"), 1, 64),
                               Range(DoubleParam("lr", 1e-4, "unused; a sweepable knob"), 0, std::nullopt, Open::kMin)}},
                   [](const Params& p, AlgorithmContext ctx) { return std::make_unique<Walker>(p, std::move(ctx)); });

}  // namespace optionher::testing

namespace optionher::testing {

void AppendPickedGoalRows(const std::vector<HindsightTransition>& piece, const std::vector<PlannedRow>& plan,
                          std::vector<RelabelledRow>* out) {
  for (const PlannedRow& row : plan) {
    const HindsightTransition& tr = piece[row.source];
    out->push_back({row.source, tr.obs, piece[row.pick.goal_step].next_achieved, tr.next_achieved, 0.0});
  }
}

namespace {

class CountingWrapper : public Wrapper {
 public:
  explicit CountingWrapper(const Params& p) : k_(static_cast<int>(p.Int("k"))) {}
  int CopiesPerTransition(int) const override { return k_; }
  void MakeRows(const HindsightContext&, const std::vector<HindsightTransition>& piece,
                const std::vector<PlannedRow>& plan, std::vector<RelabelledRow>* out) const override {
    AppendPickedGoalRows(piece, plan, out);
  }

 private:
  int k_;
};

class FinalPick : public RelabelStrategy {
 public:
  GoalPick Pick(int, int length, Rng&) const override { return {length - 1, length - 1}; }
};

Schema WrapperSchema() { return {Range(IntParam("k", 4, "copies per transition"), 0, 64)}; }

}  // namespace

// test_2her declares its conflict with test_her one way only: the manifest check must still see it
// in either order. test_her_variant stands for a wrapper added later that joins test_her's group
// instead of editing it.
OPTIONHER_REGISTER(Wrapper,
                   PluginInfo{"wrapper", "test_her", "test wrapper", WrapperSchema()}.WithConflictGroups(
                       {"goal_relabelling"}),
                   [](const Params& p, const EnvSpec&) { return std::make_unique<CountingWrapper>(p); });
OPTIONHER_REGISTER(Wrapper, PluginInfo{"wrapper", "test_2her", "test wrapper", WrapperSchema(), {"test_her"}},
                   [](const Params& p, const EnvSpec&) { return std::make_unique<CountingWrapper>(p); });
OPTIONHER_REGISTER(Wrapper,
                   PluginInfo{"wrapper", "test_her_variant", "test wrapper", WrapperSchema()}.WithConflictGroups(
                       {"goal_relabelling"}),
                   [](const Params& p, const EnvSpec&) { return std::make_unique<CountingWrapper>(p); });
// Registered under the default strategy's name so manifests with wrappers resolve here too.
OPTIONHER_REGISTER(RelabelStrategy, PluginInfo{"relabel", "future_paper", "test strategy", {}},
                   [](const Params&) { return std::make_unique<FinalPick>(); });

}  // namespace optionher::testing
