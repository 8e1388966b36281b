#include "plugins/random_policy/random_policy.h"

#include "core/atomic_file.h"
#include "core/episode_outcome.h"
#include "core/errors.h"
#include "core/registry.h"

namespace optionher {

RandomPolicy::RandomPolicy(const Params& params, AlgorithmContext ctx)
    : ctx_(std::move(ctx)), horizon_(params.Int("horizon")), env_(ctx_.make_env()),
      rng_(Rng::Stream(ctx_.seed, "random.actions")) {
  obs_ = env_->Reset(ctx_.seed);
}

nlohmann::json RandomPolicy::Iterate() {
  const EnvSpec& spec = env_->spec();
  std::vector<EpisodeOutcome> episodes;
  double episode_return = 0.0;
  int length = 0;
  std::vector<double> action(spec.action_dim);
  for (long long t = 0; t < horizon_; ++t) {
    for (auto& a : action) a = rng_.Uniform(-1.0, 1.0);
    const StepResult r = env_->Step(action);
    episode_return += r.reward;
    ++length;
    ++env_steps_;
    if (r.terminated || r.truncated) {
      episodes.push_back(ScoreEpisode(spec, r, episode_return, length));
      episode_return = 0.0;
      length = 0;
      obs_ = env_->Reset();
    } else {
      obs_ = r.obs;
    }
  }
  ++iterations_;
  nlohmann::json metrics = nlohmann::json::object();
  AddEpisodeMetrics(episodes, "", "episodes", &metrics);
  return metrics;
}

void RandomPolicy::Save(const std::string& dir) const {
  const nlohmann::json state = {{"iterations", iterations_},
                                {"env_steps", env_steps_},
                                {"rng", rng_.State()},
                                {"env", env_->Snapshot()}};
  WriteFileAtomic(dir + "/random_policy.json", state.dump());
}

void RandomPolicy::Load(const std::string& dir) {
  const std::string path = dir + "/random_policy.json";
  const nlohmann::json state = nlohmann::json::parse(ReadFile(path), nullptr, false);
  if (state.is_discarded() || !state.contains("rng") || !state.contains("env")) {
    throw UserError("corrupt checkpoint '" + path + "': delete the run folder's checkpoints to start over");
  }
  iterations_ = state["iterations"];
  env_steps_ = state["env_steps"];
  rng_.SetState(state["rng"].get<std::array<uint64_t, 6>>());
  env_->Restore(state["env"]);
}

namespace {
std::unique_ptr<Algorithm> Make(const Params& params, AlgorithmContext ctx) {
  return std::make_unique<RandomPolicy>(params, std::move(ctx));
}
}  // namespace

OPTIONHER_REGISTER(Algorithm,
                   PluginInfo{"algorithm", "random", "uniform random actions (baseline; no learning)",
                              {Range(IntParam("horizon", 2001, "env steps per iteration"), 1, std::nullopt)},
                              /*conflicts=*/{},
                              /*max_wrappers=*/0},
                   Make);

}  // namespace optionher
