#include "plugins/ddpg/ddpg.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include <ATen/Parallel.h>
#include <fmt/format.h>
#include <torch/csrc/autograd/autograd.h>

#include "core/errors.h"
#include "core/registry.h"
#include "plugins/ddpg/losses.h"

namespace optionher::ddpg {

namespace {

using Clock = std::chrono::steady_clock;
double Seconds(Clock::time_point since) { return std::chrono::duration<double>(Clock::now() - since).count(); }

torch::Tensor FloatRows(const float* values, int rows, int cols) {
  return torch::from_blob(const_cast<float*>(values), {rows, cols}, torch::kFloat32).clone();
}

torch::Tensor DoubleRowsAsFloat(const std::vector<double>& values, int rows, int cols) {
  return torch::from_blob(const_cast<double*>(values.data()), {rows, cols}, torch::kFloat64).to(torch::kFloat32);
}

}  // namespace

DdpgLearner::DdpgLearner(DdpgConfig config, AlgorithmContext context)
    : config_(config),
      context_(std::move(context)),
      env_(context_.make_env()),
      pipeline_(&context_.wrappers, context_.relabel.get(), env_.get()),
      sampler_(&pipeline_, config_.future_p(), config_.mask_terminal),
      replay_(context_.env_spec, config_.buffer_size),
      obs_norm_(context_.env_spec.obs_dim, config_.norm_eps, config_.norm_clip, config_.clip_obs),
      goal_norm_(context_.env_spec.goal_dim, config_.norm_eps, config_.norm_clip, config_.clip_obs),
      explore_random_(Rng::Stream(context_.seed, "ddpg.explore")),
      replay_random_(Rng::Stream(context_.seed, "ddpg.replay")),
      normaliser_random_(Rng::Stream(context_.seed, "ddpg.normaliser")),
      buffer_random_(Rng::Stream(context_.seed, "ddpg.buffer")),
      env_seed_(Rng::Stream(context_.seed, "env.train").NextU64()) {
  // One thread per run: parallelism comes from running cells side by side.
  at::set_num_threads(1);
  if (context_.wrappers.size() > 1) {
    throw UserError(fmt::format("algorithm 'ddpg' drives at most one hindsight wrapper, the manifest names {}: "
                                "keep one of them",
                                context_.wrappers.size()));
  }
  if (!context_.wrappers.empty() && context_.relabel == nullptr) {
    throw UserError("algorithm 'ddpg': a hindsight wrapper needs a relabel strategy (add \"relabel\": {\"name\": \"future\"})");
  }
  const EnvSpec& spec = context_.env_spec;
  const int in = spec.obs_dim + spec.goal_dim;
  actor_ = Actor(in, spec.action_dim, config_.hidden, config_.layers, max_u_);
  critic_ = Critic(in, spec.action_dim, config_.hidden, config_.layers, max_u_);
  target_actor_ = Actor(in, spec.action_dim, config_.hidden, config_.layers, max_u_);
  target_critic_ = Critic(in, spec.action_dim, config_.hidden, config_.layers, max_u_);
  Rng init = Rng::Stream(context_.seed, "ddpg.init");
  actor_->Initialise(init);
  critic_->Initialise(init);
  CopyParameters(*target_actor_, *actor_);
  CopyParameters(*target_critic_, *critic_);
  for (torch::Tensor& p : target_actor_->parameters()) p.set_requires_grad(false);
  for (torch::Tensor& p : target_critic_->parameters()) p.set_requires_grad(false);
  actor_adam_ = std::make_unique<torch::optim::Adam>(actor_->parameters(), torch::optim::AdamOptions(config_.actor_lr));
  critic_adam_ =
      std::make_unique<torch::optim::Adam>(critic_->parameters(), torch::optim::AdamOptions(config_.critic_lr));
  if (context_.eval_every > 0) eval_env_ = context_.make_env();
}

DdpgLearner::~DdpgLearner() = default;

torch::Tensor DdpgLearner::Inputs(const double* obs, const double* goal, int rows) const {
  const int o = obs_norm_.dim(), g = goal_norm_.dim();
  std::vector<float> zo(static_cast<size_t>(rows) * o), zg(static_cast<size_t>(rows) * g);
  obs_norm_.Normalise(obs, rows, zo.data());
  goal_norm_.Normalise(goal, rows, zg.data());
  return torch::cat({FloatRows(zo.data(), rows, o), FloatRows(zg.data(), rows, g)}, 1);
}

std::vector<double> DdpgLearner::Act(const GoalObs& obs, bool explore) {
  const int dims = context_.env_spec.action_dim;
  torch::Tensor u;
  {
    torch::NoGradGuard no_grad;
    u = actor_->forward(Inputs(obs.observation.data(), obs.desired_goal.data(), 1)).contiguous();
  }
  const float* p = u.data_ptr<float>();
  std::vector<double> action(p, p + dims);
  if (!explore) return action;
  // Gaussian noise, clipped to the action box, then with probability random_eps a uniform action.
  for (double& a : action) a = std::clamp(a + config_.noise_eps * max_u_ * explore_random_.Normal(), -max_u_, max_u_);
  if (explore_random_.Bernoulli(config_.random_eps)) {
    for (double& a : action) a = explore_random_.Uniform(-max_u_, max_u_);
  }
  return action;
}

StoredEpisode DdpgLearner::CollectEpisode(int iteration, std::vector<EpisodeOutcome>* outcomes) {
  const EnvSpec& spec = context_.env_spec;
  GoalObs obs = env_started_ ? env_->Reset() : env_->Reset(env_seed_);
  env_started_ = true;
  StoredEpisode episode;
  double episode_return = 0.0;
  StepResult step;
  for (int t = 0; t < spec.max_episode_steps; ++t) {
    const std::vector<double> action = Act(obs, true);
    step = env_->Step(action);
    ++env_steps_;
    const double reward = pipeline_.OnPolicyReward(iteration, step);
    episode_return += reward;
    HindsightTransition tr = TransitionOf(obs, step);
    tr.action = action;
    episode.steps.push_back(std::move(tr));
    episode.rewards.push_back(reward);
    episode.terminated.push_back(step.terminated ? 1 : 0);
    if (step.terminated || step.truncated) break;
    obs = step.obs;
  }
  AddSentinel(&episode, spec.action_dim);
  outcomes->push_back(ScoreEpisode(spec, step, episode_return, episode.length()));
  return episode;
}

void DdpgLearner::UpdateNormalisers(const std::vector<StoredEpisode>& episodes, int iteration) {
  // As baselines: as many transitions as the new episodes hold, sampled from them with relabelling,
  // feed the statistics of o and g.
  int count = 0;
  for (const StoredEpisode& e : episodes) count += e.length();
  ReplayBatch sample;
  sampler_.Sample(static_cast<int>(episodes.size()), [&episodes](int i) -> const StoredEpisode& { return episodes[i]; },
                  count, iteration, normaliser_random_, &sample);
  obs_norm_.Update(sample.obs.data(), sample.size);
  goal_norm_.Update(sample.goal.data(), sample.size);
}

void DdpgLearner::TrainStep(int iteration, IterationStats* stats) {
  const EnvSpec& spec = context_.env_spec;
  const int rows = config_.minibatch;
  const auto sample_start = Clock::now();
  batch_.Clear();
  sampler_.Sample(replay_, rows, iteration, replay_random_, &batch_);
  stats->seconds_sample += Seconds(sample_start);
  const auto update_start = Clock::now();

  const torch::Tensor z = Inputs(batch_.obs.data(), batch_.goal.data(), rows);
  const torch::Tensor z_next = Inputs(batch_.next_obs.data(), batch_.goal.data(), rows);
  const torch::Tensor u = DoubleRowsAsFloat(batch_.action, rows, spec.action_dim);
  const torch::Tensor r = FloatRows(batch_.reward.data(), rows, 1);
  const torch::Tensor bootstrap = FloatRows(batch_.bootstrap.data(), rows, 1);

  // y = r + γ·Q'(s', π'(s')), clipped to the range of returns of rewards in [−1, 0].
  torch::Tensor q_next;
  {
    torch::NoGradGuard no_grad;
    q_next = target_critic_->forward(z_next, target_actor_->forward(z_next));
  }
  const torch::Tensor target =
      CriticTarget(r, bootstrap, q_next, config_.gamma, config_.clip_target, config_.clip_return());
  const torch::Tensor q = critic_->forward(z, u);
  const torch::Tensor critic_loss = CriticLoss(q, target);
  const torch::Tensor pi = actor_->forward(z);
  const torch::Tensor actor_loss = ActorLoss(critic_->forward(z, pi), pi, config_.action_l2, max_u_);

  // Both gradients from the same pre-update networks (baselines computes them in one pass), each
  // only for its own network's parameters.
  const std::vector<torch::Tensor> critic_params = critic_->parameters(), actor_params = actor_->parameters();
  const auto critic_grads = torch::autograd::grad({critic_loss}, critic_params);
  const auto actor_grads = torch::autograd::grad({actor_loss}, actor_params);
  const double critic_value = critic_loss.item<double>(), actor_value = actor_loss.item<double>();
  if (!std::isfinite(critic_value)) throw DivergenceError(iteration, "critic loss", {}, "");
  if (!std::isfinite(actor_value)) throw DivergenceError(iteration, "actor loss", {}, "");
  for (size_t i = 0; i < critic_params.size(); ++i) critic_params[i].mutable_grad() = critic_grads[i];
  for (size_t i = 0; i < actor_params.size(); ++i) actor_params[i].mutable_grad() = actor_grads[i];
  critic_adam_->step();
  actor_adam_->step();

  stats->critic_loss += critic_value;
  stats->actor_loss += actor_value;
  stats->q += q.mean().item<double>();
  stats->steps += 1;
  stats->rows += rows;
  stats->relabelled += batch_.relabelled;
  stats->seconds_update += Seconds(update_start);
}

nlohmann::json DdpgLearner::Iterate() {
  const int iteration = iterations_;
  IterationStats stats;
  std::vector<EpisodeOutcome> outcomes;
  for (int cycle = 0; cycle < config_.cycles_per_iteration; ++cycle) {
    const auto rollout_start = Clock::now();
    std::vector<StoredEpisode> fresh;
    for (int e = 0; e < config_.episodes_per_cycle; ++e) fresh.push_back(CollectEpisode(iteration, &outcomes));
    stats.seconds_rollout += Seconds(rollout_start);
    const auto store_start = Clock::now();
    UpdateNormalisers(fresh, iteration);
    for (StoredEpisode& e : fresh) replay_.Store(std::move(e), buffer_random_);
    stats.seconds_sample += Seconds(store_start);
    for (int b = 0; b < config_.batches_per_cycle; ++b) TrainStep(iteration, &stats);
    const auto target_start = Clock::now();
    PolyakUpdate(*target_actor_, *actor_, config_.polyak);
    PolyakUpdate(*target_critic_, *critic_, config_.polyak);
    stats.seconds_update += Seconds(target_start);
  }
  for (const torch::nn::Module* net : {static_cast<torch::nn::Module*>(actor_.get()), static_cast<torch::nn::Module*>(critic_.get())}) {
    for (const torch::Tensor& p : net->parameters()) {
      if (!torch::isfinite(p).all().item<bool>()) {
        throw DivergenceError(iteration, net == actor_.get() ? "actor parameters" : "critic parameters", {}, "");
      }
    }
  }
  ++iterations_;

  nlohmann::json m = nlohmann::json::object();
  AddEpisodeMetrics(outcomes, "", "episodes", &m);
  if (stats.steps > 0) {
    m["loss_actor"] = stats.actor_loss / stats.steps;
    m["loss_critic"] = stats.critic_loss / stats.steps;
    m["q_mean"] = stats.q / stats.steps;
    m["her_share"] = static_cast<double>(stats.relabelled) / static_cast<double>(stats.rows);
  }
  m["updates"] = stats.steps;
  m["buffer_transitions"] = replay_.transitions();
  m["buffer_episodes"] = replay_.episodes();
  m["time_rollout"] = stats.seconds_rollout;
  m["time_relabel"] = stats.seconds_sample;
  m["time_update"] = stats.seconds_update;
  if (context_.eval_every > 0 && iterations_ % context_.eval_every == 0) Evaluate(&m);
  return m;
}

void DdpgLearner::Evaluate(nlohmann::json* metrics) {
  const EnvSpec& spec = context_.env_spec;
  const uint64_t seed = Rng::Stream(context_.seed, "env.eval." + std::to_string(iterations_)).NextU64();
  std::vector<EpisodeOutcome> outcomes;
  for (int e = 0; e < context_.eval_episodes; ++e) {
    GoalObs obs = e == 0 ? eval_env_->Reset(seed) : eval_env_->Reset();
    double episode_return = 0.0;
    StepResult step;
    int length = 0;
    for (int t = 0; t < spec.max_episode_steps; ++t) {
      step = eval_env_->Step(Act(obs, false));
      episode_return += step.reward;
      ++length;
      if (step.terminated || step.truncated) break;
      obs = step.obs;
    }
    outcomes.push_back(ScoreEpisode(spec, step, episode_return, length));
  }
  AddEpisodeMetrics(outcomes, "eval_", "", metrics);
}

std::string DdpgLearner::ConfigFingerprint() const {
  const EnvSpec& s = context_.env_spec;
  return nlohmann::json{{"algorithm", "ddpg"},      {"env", s.name},         {"obs_dim", s.obs_dim},
                        {"goal_dim", s.goal_dim},   {"action_dim", s.action_dim}, {"hidden", config_.hidden},
                        {"layers", config_.layers}, {"wrappers", context_.wrappers.size()}}
      .dump();
}

namespace {

std::unique_ptr<Algorithm> Make(const Params& params, AlgorithmContext context) {
  return std::make_unique<DdpgLearner>(ReadDdpgConfig(params), std::move(context));
}

}  // namespace

OPTIONHER_REGISTER(Algorithm,
                   PluginInfo{"algorithm", "ddpg",
                              "off-policy DDPG with hindsight replay through the manifest's wrapper (baselines her, "
                              "LibTorch autograd)",
                              DdpgSchema()}
                       .WithMaxWrappers(1)
                       .WithTestParams({{"cycles_per_iteration", 1},
                                        {"episodes_per_cycle", 1},
                                        {"batches_per_cycle", 2},
                                        {"minibatch", 8},
                                        {"hidden", 8},
                                        {"layers", 1}}),
                   Make);

}  // namespace optionher::ddpg
