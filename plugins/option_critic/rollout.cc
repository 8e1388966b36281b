#include "plugins/option_critic/rollout.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/errors.h"

namespace optionher::oc {

namespace {

double Seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

std::vector<float> Normalised(const PolicyView& policy, const std::vector<double>& state) {
  std::vector<float> z(state.size());
  policy.normaliser->Normalise(state.data(), 1, z.data());
  return z;
}

}  // namespace

RolloutCollector::RolloutCollector(std::unique_ptr<GoalEnv> env, const std::vector<std::unique_ptr<Wrapper>>* wrappers,
                                   const RelabelStrategy* strategy, RolloutSettings settings, uint64_t env_seed)
    : env_(std::move(env)), wrappers_(wrappers), strategy_(strategy), settings_(settings), env_seed_(env_seed) {
  const EnvSpec& spec = env_->spec();
  state_dim_ = spec.obs_dim + 2 * spec.goal_dim;
  action_dim_ = spec.action_dim;
  relabelled_upto_.assign(wrappers_ != nullptr ? wrappers_->size() : 0, 0);
}

// The network input: [observation, desired goal, achieved goal].
std::vector<double> RolloutCollector::FlatState(const GoalObs& obs) const {
  std::vector<double> s(obs.observation);
  s.insert(s.end(), obs.desired_goal.begin(), obs.desired_goal.end());
  s.insert(s.end(), obs.achieved_goal.begin(), obs.achieved_goal.end());
  return s;
}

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

void RolloutCollector::RelabelPieces(int iteration, bool at_boundary, RolloutRandom& random, RolloutResult* out) {
  if (wrappers_ == nullptr || wrappers_->empty()) {
    piece_.clear();
    return;
  }
  const auto start = std::chrono::steady_clock::now();
  const HindsightContext ctx{iteration, env_.get()};
  for (size_t w = 0; w < wrappers_->size(); ++w) {
    const Wrapper& wrapper = *(*wrappers_)[w];
    const int first = relabelled_upto_[w];
    if ((at_boundary && !wrapper.RelabelBoundaryPieces()) || first == static_cast<int>(piece_.size())) continue;
    std::vector<HindsightTransition> transitions;
    transitions.reserve(piece_.size() - first);
    for (size_t i = first; i < piece_.size(); ++i) transitions.push_back(piece_[i].transition);
    std::vector<RelabelledRow> rows;
    wrapper.Relabel(ctx, transitions, *strategy_, random.hindsight, &rows);
    if (wrapper.CopiesPerTransition(iteration) > 0) {
      ++out->diagnostics.pieces_offered;
      if (!rows.empty()) ++out->diagnostics.pieces_relabelled;
    }
    int previous_source = -1;
    for (const RelabelledRow& row : rows) {
      if (row.source < 0 || row.source >= static_cast<int>(transitions.size())) {
        throw std::logic_error(fmt::format("wrapper returned a relabelled row of step {} for a piece of {} steps",
                                           row.source, transitions.size()));
      }
      std::vector<double> state(row.obs);
      state.insert(state.end(), row.desired.begin(), row.desired.end());
      state.insert(state.end(), row.achieved.begin(), row.achieved.end());
      if (static_cast<int>(state.size()) != state_dim_) {
        throw std::logic_error("wrapper returned a relabelled row of the wrong size");
      }
      // Passes keep the piece's time order, so a source index that does not grow starts a pass.
      const bool pass_start = previous_source < 0 || row.source <= previous_source;
      out->relabelled.Append(state.data(), piece_[first + row.source].meta, pass_start, row.reward);
      previous_source = row.source;
    }
    CountRelabelledRewards(transitions, rows, &out->diagnostics);
    relabelled_upto_[w] = static_cast<int>(piece_.size());
  }
  // Drop the steps every wrapper is done with.
  int done = static_cast<int>(piece_.size());
  for (int upto : relabelled_upto_) done = std::min(done, upto);
  piece_.erase(piece_.begin(), piece_.begin() + done);
  for (int& upto : relabelled_upto_) upto -= done;
  out->relabel_seconds += Seconds(start);
}

void RolloutCollector::CountRelabelledRewards(const std::vector<HindsightTransition>& transitions,
                                              const std::vector<RelabelledRow>& rows, RolloutDiagnostics* d) const {
  const EnvSpec& spec = env_->spec();
  const int n = static_cast<int>(rows.size()), g = spec.goal_dim;
  if (n == 0) return;
  std::vector<double> achieved(static_cast<size_t>(n) * g), desired(static_cast<size_t>(n) * g), reward(n);
  for (int i = 0; i < n; ++i) {
    const std::vector<double>& next = transitions[rows[i].source].next_achieved;
    std::copy(next.begin(), next.end(), achieved.begin() + static_cast<size_t>(i) * g);
    std::copy(rows[i].desired.begin(), rows[i].desired.end(), desired.begin() + static_cast<size_t>(i) * g);
  }
  env_->ComputeReward(achieved.data(), desired.data(), n, reward.data());
  d->rows += n;
  for (int i = 0; i < n; ++i) {
    d->reward_zero += rows[i].reward == 0.0 ? 1 : 0;
    d->goal_reward_zero += reward[i] == 0.0 ? 1 : 0;
  }
  if (!spec.has_object) return;
  std::vector<double> gripper(3 * static_cast<size_t>(n)), object(3 * static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    std::copy_n(rows[i].obs.begin() + spec.gripper_pos_offset, 3, gripper.begin() + 3 * i);
    std::copy_n(rows[i].obs.begin() + spec.object_pos_offset, 3, object.begin() + 3 * i);
  }
  env_->ComputeReward(gripper.data(), object.data(), n, reward.data());
  for (int i = 0; i < n; ++i) d->object_reward_zero += reward[i] == 0.0 ? 1 : 0;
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
      GoalDistance(last.desired_goal.data(), episode_object_start_.data(), 3) <= settings_.paper_success_threshold;
}

RolloutResult RolloutCollector::Collect(const PolicyView& policy, int iteration, RolloutRandom& random) {
  const int options = policy.net->shape().options;
  const EnvSpec& spec = env_->spec();
  RolloutResult out;
  out.on_policy = RowBuffer(state_dim_, action_dim_);
  out.relabelled = RowBuffer(state_dim_, action_dim_);
  out.option_steps.assign(options, 0);
  const HindsightContext ctx{iteration, env_.get()};
  if (wrappers_ != nullptr) {
    for (const auto& wrapper : *wrappers_) out.copies_per_transition += wrapper->CopiesPerTransition(iteration);
  }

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
    double reward = step.reward;
    if (wrappers_ != nullptr) {
      for (const auto& wrapper : *wrappers_) {
        StepResult shaped = step;
        shaped.reward = reward;
        reward = wrapper->OnPolicyReward(ctx, shaped);
      }
    }
    out.on_policy.Append(state.data(), meta, false, reward);
    if (!relabelled_upto_.empty()) {
      piece_.push_back({HindsightTransition{obs_.observation, obs_.achieved_goal, obs_.desired_goal,
                                            step.obs.observation, step.obs.achieved_goal, step.reward},
                        meta});
    }
    episode_return_ += reward;
    ++episode_length_;
    if (spec.has_object) CountObjectStep(step.obs, &out.diagnostics);

    if (step.terminated || step.truncated) {
      EpisodeOutcome episode;
      episode.episode_return = episode_return_;
      episode.length = episode_length_;
      episode.success_paper = GoalDistance(step.obs.desired_goal.data(), step.obs.achieved_goal.data(),
                                           spec.goal_dim) <= settings_.paper_success_threshold;
      episode.success_env = step.is_success;
      out.episodes.push_back(episode);
      if (spec.has_object) CountObjectEpisode(step.obs, &out.diagnostics);
      RelabelPieces(iteration, /*at_boundary=*/false, random, &out);
      obs_ = env_->Reset();
      BeginEpisode(policy, random);
    } else {
      // Termination is decided after the step, at s_{t+1}; a terminated option is replaced by a
      // draw from π_I(·|s_{t+1}), which may pick the same option again.
      obs_ = std::move(step.obs);
      episode_start_ = false;
      prev_option_ = option_;
      const std::vector<float> z = Normalised(policy, FlatState(obs_));
      if (random.termination.Uniform() < ActingPolicy::Termination(*policy.net, z.data(), option_)) {
        option_ = SampleOption(policy, FlatState(obs_), random);
      }
    }
  }

  out.bootstrap.state = FlatState(obs_);
  out.bootstrap.option = option_;
  out.bootstrap.prev_option = prev_option_;
  out.bootstrap.episode_start = episode_start_;
  RelabelPieces(iteration, /*at_boundary=*/true, random, &out);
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
  out.Int("rollout.piece", static_cast<int64_t>(piece_.size()));
  out.Ints("rollout.piece.relabelled_upto", std::vector<int64_t>(relabelled_upto_.begin(), relabelled_upto_.end()));
  std::vector<double> doubles;
  std::vector<float> actions;
  std::vector<int64_t> ints;
  for (const PieceStep& s : piece_) {
    const HindsightTransition& tr = s.transition;
    for (const auto* part : {&tr.obs, &tr.achieved, &tr.desired, &tr.next_obs, &tr.next_achieved}) {
      doubles.insert(doubles.end(), part->begin(), part->end());
    }
    doubles.push_back(tr.env_reward);
    actions.insert(actions.end(), s.meta.action.begin(), s.meta.action.end());
    ints.insert(ints.end(), {s.meta.option, s.meta.prev_option, s.meta.episode_start ? 1 : 0});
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
  if (upto.size() != relabelled_upto_.size()) {
    throw UserError(fmt::format("checkpoint '{}' was written with {} hindsight wrapper(s), this run has {}",
                                in.path(), upto.size(), relabelled_upto_.size()));
  }
  for (size_t w = 0; w < upto.size(); ++w) relabelled_upto_[w] = static_cast<int>(upto[w]);
  const std::vector<int64_t> ints = in.Ints("rollout.piece.meta");
  if (ints.size() != static_cast<size_t>(steps) * 3) {
    throw UserError(fmt::format("checkpoint '{}': malformed rollout.piece.meta", in.path()));
  }
  piece_.clear();
  const double* p = doubles.data();
  auto take = [&](int n) {
    std::vector<double> v(p, p + n);
    p += n;
    return v;
  };
  for (int i = 0; i < steps; ++i) {
    PieceStep s;
    s.transition.obs = take(spec.obs_dim);
    s.transition.achieved = take(spec.goal_dim);
    s.transition.desired = take(spec.goal_dim);
    s.transition.next_obs = take(spec.obs_dim);
    s.transition.next_achieved = take(spec.goal_dim);
    s.transition.env_reward = *p++;
    s.meta.action.assign(actions.begin() + static_cast<long>(i) * action_dim_,
                         actions.begin() + static_cast<long>(i + 1) * action_dim_);
    s.meta.option = static_cast<int>(ints[3 * i]);
    s.meta.prev_option = static_cast<int>(ints[3 * i + 1]);
    s.meta.episode_start = ints[3 * i + 2] != 0;
    piece_.push_back(std::move(s));
  }
}

}  // namespace optionher::oc
