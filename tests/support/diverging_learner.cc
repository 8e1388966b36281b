// `test_diverging`: a test-only learner that diverges at a chosen iteration, the way a real one
// does when a loss turns non-finite — by throwing DivergenceError, or by returning a NaN metric.
// Otherwise it takes uniform random actions and reports a few numbers that change with the seed
// and the iteration, so a wrong resume shows in the metrics. Linked into the core tests and into
// the test build of the binary (tests/CMakeLists.txt), never into `optionher` itself.
#include <cmath>

#include "core/algorithm.h"
#include "core/atomic_file.h"
#include "core/errors.h"
#include "core/registry.h"
#include "core/rng.h"
#include "tests/support/diverging_learner.h"

namespace optionher::testing {
namespace {

int g_crash_at = -1;

class DivergingLearner : public Algorithm {
 public:
  DivergingLearner(const Params& params, AlgorithmContext ctx)
      : ctx_(std::move(ctx)), horizon_(params.Int("horizon")), diverge_at_(params.Int("diverge_at")),
        how_(params.String("how")), env_(ctx_.make_env()), rng_(Rng::Stream(ctx_.seed, "test_diverging")) {
    env_->Reset(ctx_.seed);
  }

  nlohmann::json Iterate() override {
    const int it = iterations_;
    if (it == g_crash_at) throw std::runtime_error("simulated crash");
    if (it == diverge_at_ && how_ == "throw") {
      throw DivergenceError(it, "value loss", {LogImportanceRatioReading(87.5)},
                            "set algorithm.diverge_at=-1 to avoid it");
    }
    const EnvSpec& spec = env_->spec();
    std::vector<double> action(spec.action_dim);
    int episodes = 0, successes = 0;
    double loss = 0.0;
    for (long long t = 0; t < horizon_; ++t) {
      for (double& a : action) a = rng_.Uniform(-1.0, 1.0);
      const StepResult r = env_->Step(action);
      ++env_steps_;
      loss += action[0] * action[0];
      if (r.terminated || r.truncated) {
        ++episodes;
        successes += r.is_success;
        env_->Reset();
      }
    }
    ++iterations_;
    nlohmann::json m = {{"success_paper", episodes ? static_cast<double>(successes) / episodes : 0.0},
                        {"episodes", episodes},
                        {"loss_value", loss / static_cast<double>(horizon_)},
                        {"max_log_ratio", 1.5}};
    if (it == diverge_at_ && how_ == "nan_metric") m["loss_value"] = std::nan("");
    return m;
  }

  int iterations_done() const override { return iterations_; }

  // Restores the counters and the random stream from `dir`; returns the whole saved state.
  nlohmann::json ReadLearnerState(const std::string& dir) {
    const auto s = nlohmann::json::parse(ReadFile(dir + "/test_diverging.json"), nullptr, false);
    if (s.is_discarded() || !s.is_object() || !s.contains("rng")) throw UserError("corrupt checkpoint in " + dir);
    iterations_ = s["iterations"];
    env_steps_ = s["env_steps"];
    rng_.SetState(s["rng"].get<std::array<uint64_t, 6>>());
    return s;
  }
  long long env_steps() const override { return env_steps_; }

  void Save(const std::string& dir) const override {
    const nlohmann::json s = {
        {"iterations", iterations_}, {"env_steps", env_steps_}, {"rng", rng_.State()}, {"env", env_->Snapshot()}};
    WriteFileAtomic(dir + "/test_diverging.json", s.dump());
  }

  void Load(const std::string& dir) override { env_->Restore(ReadLearnerState(dir)["env"]); }

  // The counters and the random stream; the env stays the fresh one this learner was built with.
  bool LoadLearnerState(const std::string& dir) override {
    ReadLearnerState(dir);
    return true;
  }

 private:
  AlgorithmContext ctx_;
  long long horizon_;
  long long diverge_at_;
  std::string how_;
  std::unique_ptr<GoalEnv> env_;
  Rng rng_;
  int iterations_ = 0;
  long long env_steps_ = 0;
};

}  // namespace

void CrashTestLearnersAt(int iteration) { g_crash_at = iteration; }

OPTIONHER_REGISTER(Algorithm,
                   PluginInfo{"algorithm", "test_diverging", "random actions; diverges at a chosen iteration (tests only)",
                              {Range(IntParam("horizon", 50, "env steps per iteration"), 1, std::nullopt),
                               Range(IntParam("diverge_at", -1, "iteration that diverges (-1: none)"), -1, std::nullopt),
                               ChoiceParam("how", "throw", {"throw", "nan_metric"},
                                           "throw DivergenceError, or return a NaN loss_value"),
                               Legacy(Range(DoubleParam("added_later", 1.0,
                                                        "unused; a parameter whose introduction changed the default "
                                                        "(runs before it ran with 0.5)"),
                                            0, std::nullopt),
                                      0.5)}},
                   [](const Params& p, AlgorithmContext ctx) {
                     return std::make_unique<DivergingLearner>(p, std::move(ctx));
                   });

}  // namespace optionher::testing
