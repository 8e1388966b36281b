#include "core/hindsight_pipeline.h"

#include <algorithm>
#include <chrono>
#include <stdexcept>
#include <string>
#include <utility>

#include <fmt/format.h>

#include "core/errors.h"

namespace optionher {

namespace {

double Seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

}  // namespace

void HindsightCounts::Add(const HindsightCounts& o) {
  pieces_offered += o.pieces_offered;
  pieces_relabelled += o.pieces_relabelled;
  rows += o.rows;
  reward_zero += o.reward_zero;
  goal_reward_zero += o.goal_reward_zero;
  object_reward_zero += o.object_reward_zero;
  seconds += o.seconds;
}

HindsightPipeline::HindsightPipeline(const std::vector<std::unique_ptr<Wrapper>>* wrappers,
                                     const RelabelStrategy* strategy, const GoalEnv* env)
    : wrappers_(wrappers), strategy_(strategy), env_(env) {
  if (env_ == nullptr) throw std::logic_error("HindsightPipeline needs an env");
  if (enabled() && strategy_ == nullptr) throw std::logic_error("HindsightPipeline: wrappers without a relabel strategy");
  relabelled_upto_.assign(wrapper_count(), 0);
}

double HindsightPipeline::OnPolicyReward(int iteration, const StepResult& step) const {
  if (!enabled()) return step.reward;
  const HindsightContext ctx{iteration, env_};
  // Each wrapper sees the reward the previous one made.
  StepResult shaped = step;
  for (const auto& wrapper : *wrappers_) shaped.reward = wrapper->OnPolicyReward(ctx, shaped);
  return shaped.reward;
}

int HindsightPipeline::CopiesPerTransition(int iteration) const {
  int copies = 0;
  for (int w = 0; w < wrapper_count(); ++w) copies += wrapper(w).CopiesPerTransition(iteration);
  return copies;
}

void HindsightPipeline::Record(HindsightTransition transition) {
  if (enabled()) pending_.push_back(std::move(transition));
}

std::vector<RelabelledPiece> HindsightPipeline::EndEpisode(int iteration, Rng& rng, HindsightCounts* counts) {
  return Relabel(iteration, /*at_boundary=*/false, rng, counts);
}

std::vector<RelabelledPiece> HindsightPipeline::EndIteration(int iteration, Rng& rng, HindsightCounts* counts) {
  return Relabel(iteration, /*at_boundary=*/true, rng, counts);
}

std::vector<RelabelledPiece> HindsightPipeline::Relabel(int iteration, bool at_boundary, Rng& rng,
                                                        HindsightCounts* counts) {
  std::vector<RelabelledPiece> pieces;
  if (!enabled()) return pieces;
  const auto start = std::chrono::steady_clock::now();
  const HindsightContext ctx{iteration, env_};
  for (int w = 0; w < wrapper_count(); ++w) {
    const Wrapper& wr = wrapper(w);
    const int first = relabelled_upto_[w];
    if ((at_boundary && !wr.RelabelBoundaryPieces()) || first == static_cast<int>(pending_.size())) continue;
    RelabelledPiece piece;
    piece.wrapper = w;
    piece.transitions.assign(pending_.begin() + first, pending_.end());
    RelabelPiece(wr, ctx, piece.transitions, *strategy_, rng, &piece.rows);
    if (wr.CopiesPerTransition(iteration) > 0) {
      ++counts->pieces_offered;
      if (!piece.rows.empty()) ++counts->pieces_relabelled;
    }
    CheckRows(piece.transitions, &piece.rows);
    CountRows(piece.transitions, piece.rows, counts);
    relabelled_upto_[w] = static_cast<int>(pending_.size());
    pieces.push_back(std::move(piece));
  }
  // Drop the steps every wrapper is done with.
  int done = static_cast<int>(pending_.size());
  for (int upto : relabelled_upto_) done = std::min(done, upto);
  pending_.erase(pending_.begin(), pending_.begin() + done);
  for (int& upto : relabelled_upto_) upto -= done;
  counts->seconds += Seconds(start);
  return pieces;
}

void HindsightPipeline::ReplayRows(int iteration, int w, const std::vector<HindsightTransition>& episode,
                                   const std::vector<PlannedRow>& plan, std::vector<RelabelledRow>* out,
                                   HindsightCounts* counts) const {
  if (w < 0 || w >= wrapper_count()) throw std::logic_error("HindsightPipeline::ReplayRows: no wrapper " + std::to_string(w));
  CheckPlan(env_->spec(), episode, plan);
  std::vector<RelabelledRow> rows;
  wrapper(w).MakeRows(HindsightContext{iteration, env_}, episode, plan, &rows);
  if (rows.size() != plan.size()) {
    throw std::logic_error(fmt::format("wrapper made {} rows for a plan of {}", rows.size(), plan.size()));
  }
  CheckRows(episode, &rows);
  if (counts != nullptr) CountRows(episode, rows, counts);
  out->insert(out->end(), std::make_move_iterator(rows.begin()), std::make_move_iterator(rows.end()));
}

void HindsightPipeline::CheckRows(const std::vector<HindsightTransition>& piece, std::vector<RelabelledRow>* rows) const {
  const EnvSpec& spec = env_->spec();
  int previous_source = -1;
  for (RelabelledRow& row : *rows) {
    if (row.source < 0 || row.source >= static_cast<int>(piece.size())) {
      throw std::logic_error(fmt::format("wrapper returned a relabelled row of step {} for a piece of {} steps",
                                         row.source, piece.size()));
    }
    if (static_cast<int>(row.obs.size()) != spec.obs_dim || static_cast<int>(row.desired.size()) != spec.goal_dim ||
        static_cast<int>(row.achieved.size()) != spec.goal_dim) {
      throw std::logic_error("wrapper returned a relabelled row of the wrong size");
    }
    // Passes keep the piece's time order, so a source index that does not grow starts a pass.
    row.pass_start = previous_source < 0 || row.source <= previous_source;
    previous_source = row.source;
  }
}

void HindsightPipeline::CountRows(const std::vector<HindsightTransition>& piece, const std::vector<RelabelledRow>& rows,
                                  HindsightCounts* counts) const {
  const EnvSpec& spec = env_->spec();
  const int n = static_cast<int>(rows.size()), g = spec.goal_dim;
  if (n == 0) return;
  std::vector<double> achieved(static_cast<size_t>(n) * g), desired(static_cast<size_t>(n) * g), reward(n);
  for (int i = 0; i < n; ++i) {
    const std::vector<double>& next = piece[rows[i].source].next_achieved;
    std::copy(next.begin(), next.end(), achieved.begin() + static_cast<size_t>(i) * g);
    std::copy(rows[i].desired.begin(), rows[i].desired.end(), desired.begin() + static_cast<size_t>(i) * g);
  }
  env_->ComputeReward(achieved.data(), desired.data(), n, reward.data());
  counts->rows += n;
  for (int i = 0; i < n; ++i) {
    counts->reward_zero += rows[i].reward == 0.0 ? 1 : 0;
    counts->goal_reward_zero += reward[i] == 0.0 ? 1 : 0;
  }
  if (!spec.has_object) return;
  std::vector<double> gripper(3 * static_cast<size_t>(n)), object(3 * static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    std::copy_n(rows[i].obs.begin() + spec.gripper_pos_offset, 3, gripper.begin() + 3 * i);
    std::copy_n(rows[i].obs.begin() + spec.object_pos_offset, 3, object.begin() + 3 * i);
  }
  env_->ComputeReward(gripper.data(), object.data(), n, reward.data());
  for (int i = 0; i < n; ++i) counts->object_reward_zero += reward[i] == 0.0 ? 1 : 0;
}

void HindsightPipeline::RestorePending(std::vector<HindsightTransition> pending, std::vector<int> relabelled_upto,
                                       const std::string& source) {
  if (static_cast<int>(relabelled_upto.size()) != wrapper_count()) {
    throw UserError(fmt::format("checkpoint '{}' was written with {} hindsight wrapper(s), this run has {}", source,
                                relabelled_upto.size(), wrapper_count()));
  }
  for (int upto : relabelled_upto) {
    if (upto < 0 || upto > static_cast<int>(pending.size())) {
      throw UserError(fmt::format("checkpoint '{}': a wrapper's relabelled count ({}) is outside its piece of {} steps",
                                  source, upto, pending.size()));
    }
  }
  try {
    CheckPlan(env_->spec(), pending, {});
  } catch (const std::logic_error& e) {
    throw UserError(fmt::format("checkpoint '{}': its kept episode piece does not fit env '{}' ({})", source,
                                env_->spec().name, e.what()));
  }
  pending_ = std::move(pending);
  relabelled_upto_ = std::move(relabelled_upto);
}

}  // namespace optionher
