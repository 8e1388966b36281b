#include "plugins/option_critic/option_critic.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>

#include <ATen/Parallel.h>
#include <fmt/format.h>

#include "core/errors.h"
#include "plugins/option_critic/diagnostics.h"
#include "plugins/option_critic/evaluation.h"
#include "plugins/option_critic/losses.h"

namespace optionher::oc {

namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point since) { return std::chrono::duration<double>(Clock::now() - since).count(); }

std::vector<float> ToFloat(const std::vector<double>& v) { return std::vector<float>(v.begin(), v.end()); }

NetworkShape ShapeFor(const EnvSpec& spec, const OptionCriticConfig& config) {
  NetworkShape shape;
  shape.input = spec.obs_dim + 2 * spec.goal_dim;
  shape.hidden = config.hidden;
  shape.options = config.options;
  shape.actions = spec.action_dim;
  return shape;
}

const char* kCheckpointFile = "learner.ckpt";
constexpr int64_t kCheckpointFormat = 1;

void SaveRng(CheckpointWriter& out, const std::string& name, const Rng& rng) {
  const auto state = rng.State();
  std::vector<int64_t> v(state.begin(), state.end());
  out.Ints("rng." + name, v);
}

void LoadRng(const CheckpointReader& in, const std::string& name, Rng* rng) {
  const std::vector<int64_t> v = in.Ints("rng." + name);
  *rng = RngFromState(std::vector<uint64_t>(v.begin(), v.end()),
                      fmt::format("checkpoint '{}': random stream '{}'", in.path(), name));
}

// Per option, the smallest and the largest of its intra-option log-stds.
void LogStdRange(const OptionCriticNetwork& net, std::vector<double>* low, std::vector<double>* high) {
  const int dims = net.shape().actions;
  const float* log_std = net.params() + net.layout().log_std();
  low->clear();
  high->clear();
  for (int o = 0; o < net.shape().options; ++o) {
    const float* first = log_std + static_cast<size_t>(o) * dims;
    const auto [min, max] = std::minmax_element(first, first + dims);
    low->push_back(*min);
    high->push_back(*max);
  }
}

}  // namespace

OptionCriticLearner::OptionCriticLearner(std::string algorithm, OptionCriticConfig config, AlgorithmContext context)
    : algorithm_(std::move(algorithm)),
      config_(config),
      context_(std::move(context)),
      net_(ShapeFor(context_.env_spec, config_)),
      old_net_(net_.shape()),
      normaliser_(net_.shape().input),
      optimisers_(net_.size(), config_.shared_adam, config_.adam_epsilon),
      backend_(MakeUpdateBackend(config_.backend)),
      ppo_(net_.layout(), backend_.get()),
      rollout_random_{Rng::Stream(context_.seed, "option_critic.action"),
                      Rng::Stream(context_.seed, "option_critic.option"),
                      Rng::Stream(context_.seed, "option_critic.termination"),
                      Rng::Stream(context_.seed, "option_critic.hindsight")},
      shuffle_random_(Rng::Stream(context_.seed, "option_critic.minibatch")),
      algorithm_random_(Rng::Stream(context_.seed, "option_critic." + algorithm_)) {
  // The kernels are single-threaded; keep LibTorch (the torch backend) on one thread too.
  at::set_num_threads(1);
  if (!context_.wrappers.empty() && context_.relabel == nullptr) {
    throw UserError(fmt::format("algorithm '{}': hindsight wrappers need a relabel strategy", algorithm_));
  }
  Rng init = Rng::Stream(context_.seed, "option_critic.init");
  net_.Initialise(init, config_.normc_over_option_axis);

  RolloutSettings settings;
  settings.horizon = config_.horizon;
  settings.stale_boundary_action = config_.stale_boundary_action;
  const uint64_t env_seed = Rng::Stream(context_.seed, "env.train").NextU64();
  collector_ = std::make_unique<RolloutCollector>(context_.make_env(), &context_.wrappers, context_.relabel.get(),
                                                  settings, env_seed);
  if (context_.eval_every > 0) eval_env_ = context_.make_env();
}

OptionCriticLearner::~OptionCriticLearner() = default;

nlohmann::json OptionCriticLearner::Iterate() {
  const int iteration = iterations_;
  divergence_ = DivergenceContext{iteration, {}, DivergenceAdvice()};
  // The acting policy's widest Gaussian: an option left idle while the entropy bonus raises its
  // log-std samples actions of ~exp(log-std), which is what overflows (docs/FIDELITY.md).
  std::vector<double> low, high;
  LogStdRange(net_, &low, &high);
  divergence_.Note("log_std_max", "largest intra-option log-std", *std::max_element(high.begin(), high.end()));
  max_grad_norm_ = 0.0;
  nlohmann::json metrics = nlohmann::json::object();
  const PolicyView policy{&net_, &normaliser_, config_.interest};

  // 1. Rollout of `horizon` env steps; every finished episode and the unfinished piece at the
  //    boundary are relabelled by the hindsight wrappers.
  const auto rollout_start = Clock::now();
  const RolloutResult rollout = collector_->Collect(policy, iteration, rollout_random_);
  const double rollout_seconds = Seconds(rollout_start) - rollout.hindsight.seconds;
  const auto update_start = Clock::now();

  // 2. Relabelled rows first, then on-policy rows; every network quantity is recomputed on all
  //    N rows and the bootstrap state with the pre-update network and normaliser.
  const Batch batch = AssembleBatch(rollout.relabelled, rollout.on_policy, rollout.bootstrap);
  const int rows = batch.size();
  const std::vector<double> states = batch.StatesWithBootstrap();
  std::vector<float> z_before(states.size());
  normaliser_.Normalise(states.data(), rows + 1, z_before.data());
  StateValues values;
  backend_->EvaluateStates(net_, z_before.data(), rows + 1, config_.interest, &values);
  // Finite parameters can still give non-finite option probabilities (π_I divides by Σ I·π_Ω).
  CheckFinite(divergence_, values.pi_i.data(), values.pi_i.size(), "option probabilities π_I");
  CheckFinite(divergence_, values.q.data(), values.q.size(), "option values Q");

  // 3. Advantages: option-value GAE (standardised) and λ-returns, A^Ω, A^β.
  const Advantages advantages =
      ComputeAdvantages(batch, values, config_.gamma, config_.lambda, !config_.gae_across_sequences);

  // 4. The normaliser takes in the N rows, then oldpi ← pi (normaliser included).
  if (config_.normalise_relabelled_rows) {
    normaliser_.Update(batch.rows.states.data(), rows);
  } else {
    normaliser_.Update(batch.rows.state(batch.relabelled), rows - batch.relabelled);
  }
  old_net_ = net_;

  // 5. Intra-option policies and option values (clipped PPO).
  PpoStats ppo;
  const auto ppo_start = Clock::now();
  UpdateIntraOptionPolicies(UpdateInputs{batch, values, z_before, advantages, iteration}, &ppo, &metrics);
  const double ppo_seconds = Seconds(ppo_start);

  // 6. One full-batch step each: terminations, interest, policy over options.
  TrainTerminationsAndOptionPolicies(batch, values, advantages, &metrics);
  // 7. The guard max_log_std, after every step of the update (Adam's momentum moves the log-stds on
  //    in the later steps too). A projection, so both backends and the next rollout see the same
  //    capped parameters, and a run whose log-stds stay below the cap is unchanged bit for bit.
  if (config_.max_log_std > 0.0) {
    float* log_std = net_.params() + net_.layout().log_std();
    const auto cap = static_cast<float>(config_.max_log_std);
    for (int i = 0; i < net_.shape().options * net_.shape().actions; ++i) log_std[i] = std::min(log_std[i], cap);
  }
  const double update_seconds = Seconds(update_start);
  LogStdRange(net_, &low, &high);
  metrics["log_std_min"] = low;
  metrics["log_std_max"] = high;

  ++iterations_;
  env_steps_ += config_.horizon;

  AddEpisodeMetrics(rollout.episodes, "", "episodes", &metrics);
  std::vector<double> usage;
  for (int steps : rollout.option_steps) usage.push_back(static_cast<double>(steps) / config_.horizon);
  metrics["option_usage"] = usage;
  if (ppo.steps > 0) {
    metrics["loss_policy"] = ppo.policy / ppo.steps;
    metrics["loss_value"] = ppo.value / ppo.steps;
    metrics["loss_entropy"] = ppo.entropy / ppo.steps;
    metrics["policy_entropy"] = ppo.mean_entropy / ppo.steps;
  }
  metrics["ppo_steps"] = ppo.steps;
  if (ppo.steps > 0) {
    metrics["max_loss_value"] = ppo.max_value_loss;
    metrics["max_ppo_log_ratio"] = ppo.max_log_ratio;
  }
  metrics["max_grad_norm"] = std::max(max_grad_norm_, ppo.max_grad_norm);
  metrics["rows"] = rows;
  metrics["her_rows"] = batch.relabelled;
  metrics["her_k"] = rollout.copies_per_transition;
  AddRolloutDiagnostics(context_.env_spec, rollout, &metrics);
  AddNormaliserDiagnostics(context_.env_spec, normaliser_, &metrics);
  metrics["time_rollout"] = rollout_seconds;
  metrics["time_relabel"] = rollout.hindsight.seconds;
  metrics["time_update"] = update_seconds;
  metrics["time_ppo"] = ppo_seconds;
  if (context_.eval_every > 0 && iterations_ % context_.eval_every == 0) Evaluate(&metrics);
  CheckMetricsFinite(divergence_, metrics);
  return metrics;
}

std::string OptionCriticLearner::DivergenceAdvice() const {
  std::vector<std::string> off;
  if (config_.ppo_dual_clip == 0.0) off.push_back("algorithm.ppo_dual_clip=3");
  if (config_.max_log_std == 0.0) off.push_back("algorithm.max_log_std=2");
  if (off.empty()) return "";
  return "set " + (off.size() == 1 ? off[0] : off[0] + " and " + off[1]) + " (see docs/FIDELITY.md)";
}

PpoDataset OptionCriticLearner::MakeDataset(const double* states, const float* actions, const float* advantage,
                                            const float* target, int count, int option, const float* log_ratio,
                                            const float* weight) const {
  const int in = net_.shape().input, dims = net_.shape().actions;
  PpoDataset d;
  d.size = count;
  d.z.resize(static_cast<size_t>(count) * in);
  normaliser_.Normalise(states, count, d.z.data());
  d.actions.assign(actions, actions + static_cast<size_t>(count) * dims);
  d.advantage.assign(advantage, advantage + count);
  d.target.assign(target, target + count);
  d.logp_old.resize(count);
  backend_->ActionLogProbs(old_net_, d.z.data(), d.actions.data(), count, option, d.logp_old.data());
  d.log_ratio = log_ratio ? std::vector<float>(log_ratio, log_ratio + count) : std::vector<float>(count, 0.0f);
  d.weight = weight ? std::vector<float>(weight, weight + count) : std::vector<float>(count, 1.0f);
  return d;
}

void OptionCriticLearner::TrainOption(const PpoDataset& data, int option, PpoStats* stats) {
  PpoSettings s;
  s.epochs = config_.epochs;
  s.minibatch = config_.minibatch;
  s.clip = static_cast<float>(config_.clip);
  s.entropy_coef = static_cast<float>(config_.entropy_coef);
  s.lr = static_cast<float>(config_.lr);
  s.dual_clip = static_cast<float>(config_.ppo_dual_clip);
  ppo_.Run(net_, optimisers_.ppo(), data, option, s, shuffle_random_, stats);
  // −∞ until a weighted row was seen; +∞ is the overflow itself and worth naming.
  if (stats->max_log_ratio > -INFINITY) {
    divergence_.Note("max_ppo_log_ratio", "largest PPO log-ratio", stats->max_log_ratio);
  }
  if (stats->non_finite != nullptr) {
    throw DivergenceError(divergence_.iteration, fmt::format("{} of option {}", stats->non_finite, option),
                          divergence_.readings, divergence_.advice);
  }
  CheckFinite(divergence_, net_.params(), net_.size(), fmt::format("parameters after the PPO update of option {}", option));
}

void OptionCriticLearner::CheckedStep(FlatAdam& adam, double loss, const float* grad, float lr, const char* what) {
  CheckFinite(divergence_, loss, fmt::format("{} loss", what));
  const double norm = GradientNorm(grad, net_.size());
  CheckFinite(divergence_, norm, fmt::format("{} gradient", what));
  max_grad_norm_ = std::max(max_grad_norm_, norm);
  adam.Step(net_.params(), grad, lr);
  CheckFinite(divergence_, net_.params(), net_.size(), fmt::format("parameters after the {} step", what));
}

void OptionCriticLearner::TrainTerminationsAndOptionPolicies(const Batch& batch, const StateValues& values,
                                                             const Advantages& adv, nlohmann::json* metrics) {
  const int rows = batch.size(), options = net_.shape().options;
  AlignedVector<float> z(static_cast<size_t>(rows) * net_.shape().input);
  normaliser_.Normalise(batch.rows.states.data(), rows, z.data());
  AlignedVector<float> grad(net_.size());

  // L_β = mean β(s_t, o_{t−1})·A^β_t, step size termination_lr.
  const std::vector<float> term_adv = ToFloat(adv.termination);
  std::fill(grad.begin(), grad.end(), 0.0f);
  const double termination_loss =
      backend_->TerminationLossAndGradient(net_, z.data(), rows, batch.rows.prev_option.data(), term_adv.data(),
                                           grad.data());
  CheckedStep(optimisers_.termination(), termination_loss, grad.data(), static_cast<float>(config_.termination_lr),
              "termination");
  (*metrics)["loss_termination"] = termination_loss;

  const std::vector<float> beta_prev = ToFloat(adv.beta_prev), omega_adv = ToFloat(adv.omega);
  OptionPolicyBatch option_batch;
  option_batch.count = rows;
  option_batch.z = z.data();
  option_batch.option = batch.rows.option.data();
  option_batch.beta_prev = beta_prev.data();
  option_batch.advantage = omega_adv.data();
  option_batch.scale = config_.option_losses_are_sums ? 1.0f : 1.0f / static_cast<float>(rows);

  // L_I, against the π_Ω recorded before the update; step size interest_lr.
  if (config_.interest) {
    std::fill(grad.begin(), grad.end(), 0.0f);
    const double interest_loss =
        backend_->InterestLossAndGradient(net_, option_batch, values.omega.data(), grad.data());
    CheckedStep(optimisers_.interest(), interest_loss, grad.data(), static_cast<float>(config_.interest_lr), "interest");
    (*metrics)["loss_interest"] = interest_loss;
  }

  // L_Ω, against the interest values recorded before the update (the untrained head's when
  // interest is off, as the reference does, unless that quirk is switched off); step size
  // interest_lr, not termination_lr.
  const bool recorded_interest = config_.interest || config_.omega_loss_uses_untrained_interest;
  const std::vector<float> ones(static_cast<size_t>(rows) * options, 1.0f);
  std::fill(grad.begin(), grad.end(), 0.0f);
  const double omega_loss = backend_->PolicyOverOptionsLossAndGradient(
      net_, option_batch, recorded_interest ? values.interest.data() : ones.data(),
      static_cast<float>(config_.option_entropy_coef), grad.data());
  CheckedStep(optimisers_.policy_over_options(), omega_loss, grad.data(), static_cast<float>(config_.interest_lr),
              "policy-over-options");
  (*metrics)["loss_policy_over_options"] = omega_loss;
}

void OptionCriticLearner::Evaluate(nlohmann::json* metrics) {
  const uint64_t seed = Rng::Stream(context_.seed, "env.eval." + std::to_string(iterations_)).NextU64();
  AddEpisodeMetrics(EvaluateGreedy(*eval_env_, PolicyView{&net_, &normaliser_, config_.interest},
                                   context_.eval_episodes, seed),
                    "eval_", "", metrics);
}

std::string OptionCriticLearner::ConfigFingerprint() const {
  const NetworkShape& s = net_.shape();
  return nlohmann::json{{"algorithm", algorithm_}, {"env", context_.env_spec.name}, {"input", s.input},
                        {"actions", s.actions},    {"options", s.options},           {"hidden", s.hidden},
                        {"interest", config_.interest}, {"shared_adam", config_.shared_adam}}
      .dump();
}

void OptionCriticLearner::Save(const std::string& dir) const {
  CheckpointWriter out;
  out.Int("format", kCheckpointFormat);
  out.Text("config", ConfigFingerprint());
  out.Text("layout", net_.layout().Signature());
  out.Int("iterations", iterations_);
  out.Int("env_steps", env_steps_);
  out.Floats("params", net_.params(), net_.size());
  optimisers_.Save(out);
  out.Doubles("normaliser.sum", normaliser_.sum());
  out.Doubles("normaliser.sumsq", normaliser_.sumsq());
  out.Double("normaliser.count", normaliser_.count());
  SaveRng(out, "action", rollout_random_.action);
  SaveRng(out, "option", rollout_random_.option);
  SaveRng(out, "termination", rollout_random_.termination);
  SaveRng(out, "hindsight", rollout_random_.hindsight);
  SaveRng(out, "minibatch", shuffle_random_);
  SaveRng(out, "algorithm", algorithm_random_);
  collector_->Save(out);
  SaveAlgorithmState(out);
  out.WriteFile((std::filesystem::path(dir) / kCheckpointFile).string());
}

CheckpointReader OptionCriticLearner::OpenCheckpoint(const std::string& dir) const {
  CheckpointReader in((std::filesystem::path(dir) / kCheckpointFile).string());
  if (in.Int("format") != kCheckpointFormat) {
    throw UserError(fmt::format("checkpoint '{}' has format {}, this build reads format {}", in.path(),
                                in.Int("format"), kCheckpointFormat));
  }
  const std::string expected = ConfigFingerprint(), found = in.Text("config");
  if (found != expected) {
    throw UserError(fmt::format("checkpoint '{}' was written by a different learner configuration:\n  checkpoint: "
                                "{}\n  this run:   {}\nresume with the manifest that wrote it, or start a fresh run",
                                in.path(), found, expected));
  }
  if (in.Text("layout") != net_.layout().Signature()) {
    throw UserError(fmt::format("checkpoint '{}' holds a network of another layout:\n  checkpoint: {}\n  this run:   "
                                "{}",
                                in.path(), in.Text("layout"), net_.layout().Signature()));
  }
  return in;
}

void OptionCriticLearner::ReadPolicy(const CheckpointReader& in) {
  in.Floats("params", net_.params(), net_.size());
  const int dim = normaliser_.dim();
  std::vector<double> sum(dim), sumsq(dim);
  in.Doubles("normaliser.sum", sum.data(), dim);
  in.Doubles("normaliser.sumsq", sumsq.data(), dim);
  normaliser_.SetState(std::move(sum), std::move(sumsq), in.Double("normaliser.count"));
}

void OptionCriticLearner::LoadPolicy(const std::string& dir) { ReadPolicy(OpenCheckpoint(dir)); }

void OptionCriticLearner::ReadLearnerState(const CheckpointReader& in) {
  iterations_ = static_cast<int>(in.Int("iterations"));
  env_steps_ = in.Int("env_steps");
  ReadPolicy(in);
  optimisers_.Load(in);
  LoadRng(in, "action", &rollout_random_.action);
  LoadRng(in, "option", &rollout_random_.option);
  LoadRng(in, "termination", &rollout_random_.termination);
  LoadRng(in, "hindsight", &rollout_random_.hindsight);
  LoadRng(in, "minibatch", &shuffle_random_);
  LoadRng(in, "algorithm", &algorithm_random_);
  LoadAlgorithmState(in);
}

void OptionCriticLearner::Load(const std::string& dir) {
  const CheckpointReader in = OpenCheckpoint(dir);
  ReadLearnerState(in);
  collector_->Load(in);
}

// The collector is left as built: its episode, the steps a wrapper still had to relabel and the
// env's own random state belong to the other run's env.
bool OptionCriticLearner::LoadLearnerState(const std::string& dir) {
  ReadLearnerState(OpenCheckpoint(dir));
  return true;
}

}  // namespace optionher::oc
