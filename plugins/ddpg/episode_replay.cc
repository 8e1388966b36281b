#include "plugins/ddpg/episode_replay.h"

#include <stdexcept>
#include <string>
#include <utility>

namespace optionher::ddpg {

void AddSentinel(StoredEpisode* episode, int action_dim) {
  if (episode->steps.empty() || episode->steps.size() != episode->rewards.size() ||
      episode->terminated.size() != episode->rewards.size()) {
    throw std::logic_error("ddpg: an episode to store needs one reward and one terminal flag per step");
  }
  const HindsightTransition& last = episode->steps.back();
  HindsightTransition sentinel;
  sentinel.obs = last.next_obs;
  sentinel.achieved = last.next_achieved;
  sentinel.desired = last.desired;
  sentinel.next_obs = last.next_obs;
  sentinel.next_achieved = last.next_achieved;
  sentinel.action.assign(action_dim, 0.0);
  episode->steps.push_back(std::move(sentinel));
}

void ReplayBatch::Clear() {
  size = 0;
  relabelled = 0;
  obs.clear();
  goal.clear();
  next_obs.clear();
  action.clear();
  reward.clear();
  bootstrap.clear();
}

EpisodeReplay::EpisodeReplay(EnvSpec spec, long long capacity) : spec_(std::move(spec)), capacity_(capacity) {
  if (capacity < 1) throw std::logic_error("ddpg: replay capacity must be positive");
}

namespace {

void CheckEpisode(const StoredEpisode& e, const EnvSpec& spec) {
  const int length = e.length();
  const bool sizes = length >= 1 && static_cast<int>(e.steps.size()) == length + 1 &&
                     static_cast<int>(e.terminated.size()) == length;
  if (!sizes) throw std::logic_error("ddpg: a stored episode needs L >= 1 steps, a sentinel and L flags");
  for (const HindsightTransition& t : e.steps) {
    if (static_cast<int>(t.obs.size()) != spec.obs_dim || static_cast<int>(t.next_obs.size()) != spec.obs_dim ||
        static_cast<int>(t.desired.size()) != spec.goal_dim || static_cast<int>(t.achieved.size()) != spec.goal_dim ||
        static_cast<int>(t.next_achieved.size()) != spec.goal_dim ||
        static_cast<int>(t.action.size()) != spec.action_dim) {
      throw std::logic_error("ddpg: a stored transition does not fit env '" + spec.name + "'");
    }
  }
}

}  // namespace

int EpisodeReplay::Store(StoredEpisode episode, Rng& rng) {
  CheckEpisode(episode, spec_);
  while (!episodes_.empty() && transitions_ + episode.length() > capacity_) {
    const int drop = static_cast<int>(rng.UniformInt(0, episodes()));
    transitions_ -= episodes_[drop].length();
    episodes_[drop] = std::move(episodes_.back());
    episodes_.pop_back();
  }
  transitions_ += episode.length();
  episodes_.push_back(std::move(episode));
  return episodes() - 1;
}

void EpisodeReplay::Restore(std::vector<StoredEpisode> episodes) {
  long long transitions = 0;
  for (const StoredEpisode& e : episodes) {
    CheckEpisode(e, spec_);
    transitions += e.length();
  }
  episodes_ = std::move(episodes);
  transitions_ = transitions;
}

HindsightSampler::HindsightSampler(const HindsightPipeline* pipeline, double future_p, bool mask_terminal)
    : pipeline_(pipeline), future_p_(future_p), mask_terminal_(mask_terminal) {}

void HindsightSampler::Sample(const EpisodeReplay& replay, int count, int iteration, Rng& rng, ReplayBatch* out) const {
  Sample(replay.episodes(), [&replay](int i) -> const StoredEpisode& { return replay.episode(i); }, count, iteration,
         rng, out);
}

void HindsightSampler::Sample(int choices, const std::function<const StoredEpisode&(int)>& episode, int count,
                              int iteration, Rng& rng, ReplayBatch* out) const {
  if (choices <= 0) throw std::logic_error("ddpg: sampling from no episodes");
  const bool hindsight = pipeline_ != nullptr && pipeline_->enabled() && future_p_ > 0.0;
  const auto append = [](std::vector<double>* to, const std::vector<double>& v) { to->insert(to->end(), v.begin(), v.end()); };
  std::vector<PlannedRow> plan(2);
  std::vector<RelabelledRow> rows;
  for (int i = 0; i < count; ++i) {
    const StoredEpisode& e = episode(static_cast<int>(rng.UniformInt(0, choices)));
    const int length = e.length();
    const int t = static_cast<int>(rng.UniformInt(0, length));
    const HindsightTransition& step = e.steps[t];
    append(&out->action, step.action);
    if (hindsight && rng.Uniform() < future_p_) {
      // The row of step t and, for the next state, the row of step t + 1 (the sentinel after the
      // last step) under the same pick: a wrapper that rewrites observations rewrites both alike.
      const GoalPick pick = pipeline_->strategy().Pick(t, length, rng);
      plan[0] = {t, pick};
      plan[1] = {t + 1, pick};
      rows.clear();
      pipeline_->ReplayRows(iteration, 0, e.steps, plan, &rows);
      if (rows.size() != 2) throw std::logic_error("ddpg: the wrapper made " + std::to_string(rows.size()) + " rows for 2 picks");
      append(&out->obs, rows[0].obs);
      append(&out->goal, rows[0].desired);
      append(&out->next_obs, rows[1].obs);
      out->reward.push_back(static_cast<float>(rows[0].reward));
      out->bootstrap.push_back(1.0f);
      ++out->relabelled;
    } else {
      append(&out->obs, step.obs);
      append(&out->goal, step.desired);
      append(&out->next_obs, step.next_obs);
      out->reward.push_back(static_cast<float>(e.rewards[t]));
      out->bootstrap.push_back(mask_terminal_ && e.terminated[t] ? 0.0f : 1.0f);
    }
  }
  out->size += count;
}

}  // namespace optionher::ddpg
