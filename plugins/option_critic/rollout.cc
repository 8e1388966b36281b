#include "plugins/option_critic/rollout.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/errors.h"

namespace optionher::oc {

namespace {

std::vector<float> Normalised(const PolicyView& policy, const std::vector<double>& state) {
  std::vector<float> z(state.size());
  policy.normaliser->Normalise(state.data(), 1, z.data());
  return z;
}

// A step's row metadata travels through the hindsight pipeline as the transition's action and
// tags {o_t, o_{t−1}, episode start}; floats survive the round trip through double exactly.
constexpr size_t kMetaTags = 3;

void PutMeta(const RowMeta& meta, HindsightTransition* tr) {
  tr->action.assign(meta.action.begin(), meta.action.end());
  tr->tags = {meta.option, meta.prev_option, meta.episode_start ? 1 : 0};
}

RowMeta GetMeta(const HindsightTransition& tr) {
  RowMeta meta;
  meta.action.assign(tr.action.begin(), tr.action.end());
  meta.option = static_cast<int>(tr.tags[0]);
  meta.prev_option = static_cast<int>(tr.tags[1]);
  meta.episode_start = tr.tags[2] != 0;
  return meta;
}

}  // namespace

std::vector<double> FlatState(const GoalObs& obs) {
  std::vector<double> s(obs.observation);
  s.insert(s.end(), obs.desired_goal.begin(), obs.desired_goal.end());
  s.insert(s.end(), obs.achieved_goal.begin(), obs.achieved_goal.end());
  return s;
}

std::vector<float> PolicyInput(const PolicyView& policy, const GoalObs& obs) {
  return Normalised(policy, FlatState(obs));
}

RolloutCollector::RolloutCollector(std::unique_ptr<GoalEnv> env, const std::vector<std::unique_ptr<Wrapper>>* wrappers,
                                   const RelabelStrategy* strategy, RolloutSettings settings, uint64_t env_seed)
    : env_(std::move(env)), hindsight_(wrappers, strategy, env_.get()), settings_(settings), env_seed_(env_seed) {
  const EnvSpec& spec = env_->spec();
  state_dim_ = spec.obs_dim + 2 * spec.goal_dim;
  action_dim_ = spec.action_dim;
}

// The network input: [observation, desired goal, achieved goal].

std::vector<float> RolloutCollector::SampleAction(const PolicyView& policy, const std::vector<double>& state,
                                                  int option, RolloutRandom& random) const {
  const OptionCriticNetwork& net = *policy.net;
  const std::vector<float> z = Normalised(policy, state);
  std::vector<float> action(action_dim_);
  ActingPolicy::ActionMean(net, z.data(), option, action.data());
  const float* log_std = net.params() + net.layout().log_std() + static_cast<size_t>(option) * action_dim_;
  for (int d = 0; d < action_dim_; ++d) action[d] += std::exp(log_std[d]) * static_cast<float>(random.action.Normal());
  return action;
}

int RolloutCollector::SampleOption(const PolicyView& policy, const std::vector<double>& state,
                                   RolloutRandom& random) const {
  const int options = policy.net->shape().options;
  const std::vector<float> z = Normalised(policy, state);
  std::vector<float> pi(options);
  ActingPolicy::OptionProbabilities(*policy.net, z.data(), policy.interest, pi.data());
  return SampleCategorical(pi.data(), options, random.option);
}

void RolloutCollector::BeginEpisode(const PolicyView& policy, RolloutRandom& random) {
  const EnvSpec& spec = env_->spec();
  if (spec.has_object) {
    const double* object = obs_.observation.data() + spec.object_pos_offset;
    episode_object_start_.assign(object, object + 3);
  }
  option_ = SampleOption(policy, FlatState(obs_), random);
  prev_option_ = option_;
  episode_start_ = true;
  episode_return_ = 0.0;
  episode_length_ = 0;
}

void RolloutCollector::AppendRelabelled(const std::vector<RelabelledPiece>& pieces, RolloutResult* out) const {
  std::vector<double> state(state_dim_);
  for (const RelabelledPiece& piece : pieces) {
    // Every pass reuses the piece's steps: unpack each step's metadata once.
    std::vector<RowMeta> metas;
    metas.reserve(piece.transitions.size());
    for (const HindsightTransition& tr : piece.transitions) metas.push_back(GetMeta(tr));
    for (const RelabelledRow& row : piece.rows) {
      std::copy(row.obs.begin(), row.obs.end(), state.begin());
      std::copy(row.desired.begin(), row.desired.end(), state.begin() + row.obs.size());
      std::copy(row.achieved.begin(), row.achieved.end(), state.begin() + row.obs.size() + row.desired.size());
      out->relabelled.Append(state.data(), metas[row.source], row.pass_start, row.reward);
    }
  }
}

void RolloutCollector::CountObjectStep(const GoalObs& next, RolloutDiagnostics* d) const {
  const EnvSpec& spec = env_->spec();
  const double* grip = next.observation.data() + spec.gripper_pos_offset;
  const double* object = next.observation.data() + spec.object_pos_offset;
  const double distance = GoalDistance(grip, object, 3);
  ++d->object_steps;
  d->object_hits += distance <= spec.distance_threshold ? 1 : 0;
  d->gripper_object_distance += distance;
}

void RolloutCollector::CountObjectEpisode(const GoalObs& last, RolloutDiagnostics* d) const {
  const EnvSpec& spec = env_->spec();
  const double* object = last.observation.data() + spec.object_pos_offset;
  d->object_displacement += GoalDistance(object, episode_object_start_.data(), 3);
  d->unmoved_successes +=
      GoalDistance(last.desired_goal.data(), episode_object_start_.data(), 3) <= spec.paper_success_threshold;
}

RolloutResult RolloutCollector::Collect(const PolicyView& policy, int iteration, RolloutRandom& random) {
  const int options = policy.net->shape().options;
  const EnvSpec& spec = env_->spec();
  RolloutResult out;
  out.on_policy = RowBuffer(state_dim_, action_dim_);
  out.relabelled = RowBuffer(state_dim_, action_dim_);
  out.option_steps.assign(options, 0);
  out.copies_per_transition = hindsight_.CopiesPerTransition(iteration);

  if (!started_) {
    obs_ = env_->Reset(env_seed_);
    BeginEpisode(policy, random);
    started_ = true;
  }

  for (int t = 0; t < settings_.horizon; ++t) {
    const std::vector<double> state = FlatState(obs_);
    RowMeta meta;
    meta.action = pending_action_ ? *pending_action_ : SampleAction(policy, state, option_, random);
    pending_action_.reset();
    meta.option = option_;
    meta.prev_option = prev_option_;
    meta.episode_start = episode_start_;
    ++out.option_steps[option_];

    const std::vector<double> env_action(meta.action.begin(), meta.action.end());
    StepResult step = env_->Step(env_action);
    const double reward = hindsight_.OnPolicyReward(iteration, step);
    out.on_policy.Append(state.data(), meta, false, reward);
    if (hindsight_.enabled()) {
      HindsightTransition tr = TransitionOf(obs_, step);
      PutMeta(meta, &tr);
      hindsight_.Record(std::move(tr));
    }
    episode_return_ += reward;
    ++episode_length_;
    if (spec.has_object) CountObjectStep(step.obs, &out.diagnostics);

    if (step.terminated || step.truncated) {
      out.episodes.push_back(ScoreEpisode(spec, step, episode_return_, episode_length_));
      if (spec.has_object) CountObjectEpisode(step.obs, &out.diagnostics);
      AppendRelabelled(hindsight_.EndEpisode(iteration, random.hindsight, &out.hindsight), &out);
      obs_ = env_->Reset();
      BeginEpisode(policy, random);
    } else {
      // Termination is decided after the step, at s_{t+1}; a terminated option is replaced by a
      // draw from π_I(·|s_{t+1}), which may pick the same option again.
      obs_ = std::move(step.obs);
      episode_start_ = false;
      prev_option_ = option_;
      const std::vector<float> z = PolicyInput(policy, obs_);
      if (random.termination.Uniform() < ActingPolicy::Termination(*policy.net, z.data(), option_)) {
        option_ = SampleOption(policy, FlatState(obs_), random);
      }
    }
  }

  out.bootstrap.state = FlatState(obs_);
  out.bootstrap.option = option_;
  out.bootstrap.prev_option = prev_option_;
  out.bootstrap.episode_start = episode_start_;
  AppendRelabelled(hindsight_.EndIteration(iteration, random.hindsight, &out.hindsight), &out);
  if (settings_.stale_boundary_action) pending_action_ = SampleAction(policy, out.bootstrap.state, option_, random);
  return out;
}

void RolloutCollector::Save(CheckpointWriter& out) const {
  out.Int("rollout.started", started_ ? 1 : 0);
  out.Text("rollout.env", env_->Snapshot().dump());
  out.Doubles("rollout.obs.observation", obs_.observation);
  out.Doubles("rollout.obs.achieved", obs_.achieved_goal);
  out.Doubles("rollout.obs.desired", obs_.desired_goal);
  out.Ints("rollout.options", {option_, prev_option_, episode_start_ ? 1 : 0, episode_length_});
  out.Double("rollout.episode_return", episode_return_);
  out.Int("rollout.has_pending_action", pending_action_ ? 1 : 0);
  out.Doubles("rollout.episode_object_start", episode_object_start_);
  if (pending_action_) out.Floats("rollout.pending_action", *pending_action_);

  // The running episode's steps a wrapper still has to relabel (none at a boundary unless a
  // wrapper keeps boundary pieces).
  const std::vector<HindsightTransition>& piece = hindsight_.pending();
  const std::vector<int>& upto = hindsight_.relabelled_upto();
  out.Int("rollout.piece", static_cast<int64_t>(piece.size()));
  out.Ints("rollout.piece.relabelled_upto", std::vector<int64_t>(upto.begin(), upto.end()));
  std::vector<double> doubles;
  std::vector<float> actions;
  std::vector<int64_t> ints;
  for (const HindsightTransition& tr : piece) {
    for (const auto* part : {&tr.obs, &tr.achieved, &tr.desired, &tr.next_obs, &tr.next_achieved}) {
      doubles.insert(doubles.end(), part->begin(), part->end());
    }
    doubles.push_back(tr.env_reward);
    actions.insert(actions.end(), tr.action.begin(), tr.action.end());
    ints.insert(ints.end(), tr.tags.begin(), tr.tags.end());
  }
  out.Doubles("rollout.piece.transitions", doubles);
  out.Floats("rollout.piece.actions", actions);
  out.Ints("rollout.piece.meta", ints);
}

void RolloutCollector::Load(const CheckpointReader& in) {
  const EnvSpec& spec = env_->spec();
  started_ = in.Int("rollout.started") != 0;
  try {
    env_->Restore(nlohmann::json::parse(in.Text("rollout.env")));
  } catch (const nlohmann::json::exception& e) {
    throw UserError(fmt::format("checkpoint '{}': the env snapshot does not parse ({}); resume from another "
                                "checkpoint or start a fresh run",
                                in.path(), e.what()));
  }
  auto read = [&](const std::string& name, int size) {
    std::vector<double> v(started_ ? size : 0);
    in.Doubles(name, v.data(), v.size());
    return v;
  };
  obs_.observation = read("rollout.obs.observation", spec.obs_dim);
  obs_.achieved_goal = read("rollout.obs.achieved", spec.goal_dim);
  obs_.desired_goal = read("rollout.obs.desired", spec.goal_dim);
  const std::vector<int64_t> options = in.Ints("rollout.options");
  if (options.size() != 4) throw UserError(fmt::format("checkpoint '{}': malformed rollout.options", in.path()));
  option_ = static_cast<int>(options[0]);
  prev_option_ = static_cast<int>(options[1]);
  episode_start_ = options[2] != 0;
  episode_length_ = static_cast<int>(options[3]);
  episode_return_ = in.Double("rollout.episode_return");
  // Checkpoints written before this diagnostic existed: the object's current position stands in.
  if (in.Has("rollout.episode_object_start")) {
    episode_object_start_ = in.Doubles("rollout.episode_object_start");
  } else if (spec.has_object && started_) {
    const double* object = obs_.observation.data() + spec.object_pos_offset;
    episode_object_start_.assign(object, object + 3);
  }
  pending_action_.reset();
  if (in.Int("rollout.has_pending_action")) {
    std::vector<float> action(action_dim_);
    in.Floats("rollout.pending_action", action.data(), action.size());
    pending_action_ = action;
  }

  const int steps = static_cast<int>(in.Int("rollout.piece"));
  const int per_step = 2 * spec.obs_dim + 3 * spec.goal_dim + 1;  // obs, ag, g, next obs, next ag, r
  std::vector<double> doubles(static_cast<size_t>(steps) * per_step);
  std::vector<float> actions(static_cast<size_t>(steps) * action_dim_);
  in.Doubles("rollout.piece.transitions", doubles.data(), doubles.size());
  in.Floats("rollout.piece.actions", actions.data(), actions.size());
  const std::vector<int64_t> upto = in.Ints("rollout.piece.relabelled_upto");
  const std::vector<int64_t> ints = in.Ints("rollout.piece.meta");
  if (ints.size() != static_cast<size_t>(steps) * kMetaTags) {
    throw UserError(fmt::format("checkpoint '{}': malformed rollout.piece.meta", in.path()));
  }
  std::vector<HindsightTransition> piece;
  const double* p = doubles.data();
  auto take = [&](int n) {
    std::vector<double> v(p, p + n);
    p += n;
    return v;
  };
  for (int i = 0; i < steps; ++i) {
    HindsightTransition tr;
    tr.obs = take(spec.obs_dim);
    tr.achieved = take(spec.goal_dim);
    tr.desired = take(spec.goal_dim);
    tr.next_obs = take(spec.obs_dim);
    tr.next_achieved = take(spec.goal_dim);
    tr.env_reward = *p++;
    tr.action.assign(actions.begin() + static_cast<long>(i) * action_dim_,
                     actions.begin() + static_cast<long>(i + 1) * action_dim_);
    tr.tags.assign(ints.begin() + static_cast<long>(i * kMetaTags), ints.begin() + static_cast<long>((i + 1) * kMetaTags));
    piece.push_back(std::move(tr));
  }
  hindsight_.RestorePending(std::move(piece), std::vector<int>(upto.begin(), upto.end()), in.path());
}

}  // namespace optionher::oc
