// The option-critic learner shared by `moc` and `ioc`: one iteration is a rollout with
// hindsight relabelling, full-batch recomputation of every network quantity, the advantages,
// the normaliser update, the intra-option PPO updates (the part MOC and IOC do differently),
// and one full-batch step each for the terminations, the interest functions and the policy
// over options — all through the shared Adam, in the reference's order.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/algorithm.h"
#include "plugins/option_critic/advantages.h"
#include "plugins/option_critic/batch.h"
#include "plugins/option_critic/config.h"
#include "plugins/option_critic/divergence.h"
#include "plugins/option_critic/networks.h"
#include "plugins/option_critic/normaliser.h"
#include "plugins/option_critic/optimisers.h"
#include "plugins/option_critic/ppo_update.h"
#include "plugins/option_critic/rollout.h"
#include "plugins/option_critic/update_backend.h"

namespace optionher::oc {

class OptionCriticLearner : public Algorithm {
 public:
  OptionCriticLearner(std::string algorithm, OptionCriticConfig config, AlgorithmContext context);
  ~OptionCriticLearner() override;

  nlohmann::json Iterate() final;
  int iterations_done() const final { return iterations_; }
  long long env_steps() const final { return env_steps_; }
  void Save(const std::string& dir) const final;
  void Load(const std::string& dir) final;
  bool LoadLearnerState(const std::string& dir) final;
  // Restores only what acting needs (the network and the normaliser) from a checkpoint that Save
  // wrote for this configuration, leaving the env, counters, optimiser and streams as built: the
  // policy can then act on an env other than the one it was trained on.
  void LoadPolicy(const std::string& dir);
  PolicyView policy() const { return PolicyView{&net_, &normaliser_, config_.interest}; }

  const OptionCriticNetwork& network() const { return net_; }

 protected:
  // Everything the intra-option update may use, for the N rows of this iteration.
  struct UpdateInputs {
    const Batch& batch;
    const StateValues& values;          // pre-update network and normaliser; rows + bootstrap
    const std::vector<float>& z_before; // rows + bootstrap under the pre-update normaliser
    const Advantages& advantages;
    int iteration;
  };

  // Trains the intra-option policies and option values (MOC: every option on every row; IOC:
  // each option on its own rows), through TrainOption. May add its own metrics.
  virtual void UpdateIntraOptionPolicies(const UpdateInputs& in, PpoStats* stats, nlohmann::json* metrics) = 0;
  // Algorithm-specific state that a checkpoint must carry.
  virtual void SaveAlgorithmState(CheckpointWriter& out) const { (void)out; }
  virtual void LoadAlgorithmState(const CheckpointReader& in) { (void)in; }

  // A PPO dataset of `count` raw states: normalised with the current (post-update) normaliser,
  // with log π_old,o(a|s) from the snapshot taken right after the normaliser update. A null
  // `log_ratio` / `weight` means 0 / 1 (plain per-option PPO).
  PpoDataset MakeDataset(const double* states, const float* actions, const float* advantage, const float* target,
                         int count, int option, const float* log_ratio = nullptr, const float* weight = nullptr) const;
  void TrainOption(const PpoDataset& data, int option, PpoStats* stats);

  // The switch a person can set to avoid a divergence of this learner ("" if none is known).
  virtual std::string DivergenceAdvice() const;
  // MOC reports the largest pre-truncation importance log-ratio of an iteration that uses the
  // ratios, so that a divergence message can name it.
  void NoteImportanceLogRatio(double max_log_ratio) {
    const DivergenceReading reading = LogImportanceRatioReading(max_log_ratio);
    divergence_.Note(reading.key, reading.label, reading.value);
  }
  const DivergenceContext& divergence_context() const { return divergence_; }

  const OptionCriticConfig& config() const { return config_; }
  const OptionCriticNetwork& old_network() const { return old_net_; }
  // What computes the update's inference, losses and gradients (the `backend` parameter).
  UpdateBackend& backend() { return *backend_; }
  // A stream for the algorithm's own draws (MOC's η coin).
  Rng& algorithm_random() { return algorithm_random_; }

 private:
  void TrainTerminationsAndOptionPolicies(const Batch& batch, const StateValues& values, const Advantages& adv,
                                          nlohmann::json* metrics);
  void Evaluate(nlohmann::json* metrics);
  // One full-batch Adam step whose loss, gradient and resulting parameters must be finite.
  void CheckedStep(FlatAdam& adam, double loss, const float* grad, float lr, const char* what);
  std::string ConfigFingerprint() const;
  // Opens `dir`'s checkpoint and checks its format, configuration and network layout.
  CheckpointReader OpenCheckpoint(const std::string& dir) const;
  void ReadPolicy(const CheckpointReader& in);
  // Everything Save wrote but the collector's (its episode and env).
  void ReadLearnerState(const CheckpointReader& in);

  std::string algorithm_;
  OptionCriticConfig config_;
  AlgorithmContext context_;
  OptionCriticNetwork net_;
  OptionCriticNetwork old_net_;
  RunningNormaliser normaliser_;
  Optimisers optimisers_;
  std::unique_ptr<UpdateBackend> backend_;
  PpoUpdater ppo_;
  RolloutRandom rollout_random_;
  Rng shuffle_random_;
  Rng algorithm_random_;
  std::unique_ptr<RolloutCollector> collector_;
  std::unique_ptr<GoalEnv> eval_env_;
  int iterations_ = 0;
  long long env_steps_ = 0;
  DivergenceContext divergence_;  // this iteration's, for the finite checks
  double max_grad_norm_ = 0.0;    // largest gradient norm of this iteration's Adam steps
};

}  // namespace optionher::oc
