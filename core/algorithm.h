// The `algorithm` plugin interface: a learner that runs one iteration (rollout + update) at a
// time and returns named metrics. Logging, checkpoint placement and progress are the runner's.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/goal_env.h"
#include "core/hindsight.h"
#include "core/params.h"

namespace optionher {

struct AlgorithmContext {
  EnvSpec env_spec;
  // Builds a fresh, independent env (training env, evaluation env, ...).
  std::function<std::unique_ptr<GoalEnv>()> make_env;
  std::vector<std::unique_ptr<Wrapper>> wrappers;  // in manifest order; may be empty
  std::unique_ptr<RelabelStrategy> relabel;        // null when there is no wrapper
  uint64_t seed = 0;
  int eval_every = 0;     // deterministic evaluation every N iterations (0 = never)
  int eval_episodes = 10;
};

class Algorithm {
 public:
  static constexpr const char* kKind = "algorithm";
  using Factory = std::function<std::unique_ptr<Algorithm>(const Params&, AlgorithmContext)>;
  virtual ~Algorithm() = default;

  // Runs iteration `iterations_done()` and returns its metrics as a flat JSON object of numbers
  // (or arrays of numbers, e.g. option_usage). See docs/METRICS.md for the names.
  virtual nlohmann::json Iterate() = 0;
  virtual int iterations_done() const = 0;
  // Total environment steps taken for training so far.
  virtual long long env_steps() const = 0;

  // Writes the complete learner state (networks, optimiser, normaliser, RNG states, env
  // snapshot, counters) into the existing empty directory `dir`. The runner makes it atomic.
  virtual void Save(const std::string& dir) const = 0;
  // Restores from a directory written by Save; throws UserError on a corrupt or mismatched one.
  virtual void Load(const std::string& dir) = 0;
  // Takes over the learner state of another run's checkpoint (written by Save of the same learner
  // configuration) but not its env: networks, optimiser, normaliser, counters and random streams
  // continue, and the next Iterate() starts a fresh episode in this learner's own env. How a run
  // starts from another's (run.init_from), e.g. to change the physics engine mid-training.
  // Returns false for a learner that cannot (the runner then names it); throws UserError on a
  // corrupt or mismatched checkpoint.
  virtual bool LoadLearnerState(const std::string& dir) {
    (void)dir;
    return false;
  }
};

}  // namespace optionher
