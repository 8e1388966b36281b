#include "envs/fetch/fetch_env.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <fmt/format.h>

#include "core/errors.h"
#include "envs/fetch/episode_sampling.h"
#include "envs/fetch/fetch_geometry.h"
#include "envs/fetch/observation.h"

namespace optionher::fetch {

namespace {

// Snapshots keep doubles as their bit patterns so no JSON writer or reader can round them.
uint64_t Bits(double x) {
  uint64_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  return bits;
}

double FromBits(uint64_t bits) {
  double x;
  std::memcpy(&x, &bits, sizeof x);
  return x;
}

Rng EpisodeStream(uint64_t seed) { return Rng::Stream(seed, "fetch.episodes"); }
Rng PlacementStream(uint64_t seed) { return Rng::Stream(seed, "fetch.object_placement"); }

// Strict readers for Restore: a malformed snapshot is a user error that names the bad field.
class SnapshotReader {
 public:
  SnapshotReader(const nlohmann::json& snapshot, const std::string& env) : snapshot_(snapshot), env_(env) {
    if (!snapshot_.is_object()) Fail("not a JSON object");
  }

  [[noreturn]] void Fail(const std::string& why) const {
    throw UserError(fmt::format("{}: cannot restore snapshot: {}", env_, why));
  }

  const nlohmann::json& Field(const char* key) const {
    if (!snapshot_.contains(key)) Fail(fmt::format("'{}' is missing", key));
    return snapshot_[key];
  }

  std::vector<uint64_t> Words(const nlohmann::json& value, size_t count, const std::string& what) const {
    if (!value.is_array() || value.size() != count) Fail(fmt::format("'{}' must hold {} integers", what, count));
    std::vector<uint64_t> out;
    for (const auto& word : value) {
      if (!word.is_number_unsigned()) Fail(fmt::format("'{}' must hold unsigned integers", what));
      out.push_back(word.get<uint64_t>());
    }
    return out;
  }

  Rng RandomState(const char* key) const {
    return RngFromJson(Field(key), fmt::format("{}: cannot restore snapshot: '{}'", env_, key));
  }

 private:
  const nlohmann::json& snapshot_;
  std::string env_;
};

}  // namespace

FetchEnv::FetchEnv(FetchTask task, const Params& params)
    : task_(std::move(task)), settings_(ParseFetchSettings(params, task_)), rng_(EpisodeStream(0)) {
  engine_ = MakeFetchEngine(settings_.engine, task_, settings_);
  const bool object = HasObject(task_);
  spec_.name = task_.name;
  spec_.obs_dim = object ? kObservationSizeWithObject : kObservationSizeWithoutObject;
  spec_.goal_dim = 3;
  spec_.action_dim = kActionDim;
  spec_.max_episode_steps = kMaxEpisodeSteps;
  spec_.has_object = object;
  spec_.distance_threshold = kDistanceThreshold;
  spec_.paper_success_threshold = task_.paper_success_threshold;
  spec_.gripper_pos_offset = kGripPosOffset;
  spec_.object_pos_offset = object ? kObjectPosOffset : -1;
  spec_.object_rel_pos_offset = object ? kObjectRelPosOffset : -1;
  spec_.object_moved_tolerance = task_.object_moved_tolerance;
  if (settings_.object_placement == ObjectPlacement::kPerRun) {
    Rng placement = PlacementStream(0);  // until a seeded Reset says otherwise
    run_object_xy_ = SampleObjectXY(placement, task_);
  }
}

const FetchPhysics& FetchEnv::world() const {
  if (!world_) throw std::logic_error(task_.name + ": no episode yet (call Reset first)");
  return *world_;
}

FetchEnv::EpisodeStart FetchEnv::DrawEpisodeStart(Rng& rng, const std::array<double, 2>& run_object_xy) const {
  EpisodeStart start;
  if (HasObject(task_)) {
    switch (settings_.object_placement) {
      case ObjectPlacement::kFixed: start.object_xy = task_.fixed_object_xy; break;
      case ObjectPlacement::kPerRun: start.object_xy = run_object_xy; break;
      case ObjectPlacement::kPerEpisode: start.object_xy = SampleObjectXY(rng, task_); break;
    }
  }
  start.goal = SampleGoal(rng, task_);
  return start;
}

GoalObs FetchEnv::Reset(std::optional<uint64_t> seed) {
  if (seed) {
    rng_ = EpisodeStream(*seed);
    if (settings_.object_placement == ObjectPlacement::kPerRun) {
      Rng placement = PlacementStream(*seed);
      run_object_xy_ = SampleObjectXY(placement, task_);
    }
  }
  episode_rng_ = rng_;
  const EpisodeStart start = DrawEpisodeStart(rng_, run_object_xy_);
  world_ = engine_->NewEpisode(start.object_xy);
  goal_ = start.goal;
  actions_.clear();
  return Observe();
}

void FetchEnv::Apply(FetchPhysics& world, const std::array<double, kActionDim>& clipped) const {
  const double scale = settings_.drive_gain * geometry::kActionScale;
  world.Step({clipped[0] * scale, clipped[1] * scale, clipped[2] * scale}, task_.block_gripper ? 0.0 : clipped[3]);
}

StepResult FetchEnv::Step(const std::vector<double>& action) {
  // Every check comes before anything changes, so a rejected call leaves the env as it was.
  CheckAction(action, kActionDim, task_.name);
  if (!world_) throw UserError(task_.name + ": Step before Reset");
  if (elapsed_steps() >= kMaxEpisodeSteps) {
    throw UserError(fmt::format("{}: the episode ended (truncated after {} steps); call Reset before stepping again",
                                task_.name, kMaxEpisodeSteps));
  }
  std::array<double, kActionDim> clipped{};
  for (int i = 0; i < kActionDim; ++i) clipped[i] = std::clamp(action[i], -1.0, 1.0);
  Apply(*world_, clipped);
  actions_.push_back(clipped);

  StepResult result;
  result.obs = Observe();
  const double d = GoalDistance(result.obs.achieved_goal.data(), result.obs.desired_goal.data(), 3);
  ComputeReward(result.obs.achieved_goal.data(), result.obs.desired_goal.data(), 1, &result.reward);
  result.is_success = d < kDistanceThreshold;  // strict, unlike the reward's ≤ (as the reference)
  result.terminated = false;
  result.truncated = elapsed_steps() >= kMaxEpisodeSteps;
  return result;
}

GoalObs FetchEnv::Observe() const {
  GoalObs obs;
  obs.observation = BuildObservation(*world_);
  const int offset = HasObject(task_) ? kObjectPosOffset : kGripPosOffset;
  obs.achieved_goal.assign(obs.observation.begin() + offset, obs.observation.begin() + offset + 3);
  obs.desired_goal.assign(goal_.begin(), goal_.end());
  return obs;
}

nlohmann::json FetchEnv::Snapshot() const {
  nlohmann::json actions = nlohmann::json::array();
  for (const auto& a : actions_) actions.push_back({Bits(a[0]), Bits(a[1]), Bits(a[2]), Bits(a[3])});
  return {{"env", task_.name},
          {"settings", SettingsToJson(settings_, task_)},
          {"started", world_ != nullptr},
          {"episode_rng", RngToJson(episode_rng_)},
          {"rng", RngToJson(rng_)},
          {"run_object_xy", {Bits(run_object_xy_[0]), Bits(run_object_xy_[1])}},
          {"actions", actions}};
}

void FetchEnv::Restore(const nlohmann::json& snapshot) {
  // Read and check everything, rebuild and replay into locals, then commit: a bad snapshot
  // leaves the env untouched.
  const SnapshotReader in(snapshot, task_.name);
  if (in.Field("env") != task_.name) in.Fail(fmt::format("it was taken from {}", in.Field("env").dump()));
  if (in.Field("settings") != SettingsToJson(settings_, task_)) {
    in.Fail(fmt::format("it was taken with parameters {}, this env has {}", in.Field("settings").dump(),
                        SettingsToJson(settings_, task_).dump()));
  }
  if (!in.Field("started").is_boolean()) in.Fail("'started' must be true or false");
  const bool started = in.Field("started").get<bool>();
  const Rng episode_rng = in.RandomState("episode_rng");
  const Rng rng_state = in.RandomState("rng");
  const auto xy_bits = in.Words(in.Field("run_object_xy"), 2, "run_object_xy");
  const auto& action_list = in.Field("actions");
  if (!action_list.is_array() || action_list.size() > static_cast<size_t>(kMaxEpisodeSteps) ||
      (!started && !action_list.empty())) {
    in.Fail(fmt::format("'actions' must be a list of at most {} actions of an episode", kMaxEpisodeSteps));
  }
  std::vector<std::array<double, kActionDim>> actions;
  for (const auto& a : action_list) {
    const auto words = in.Words(a, kActionDim, "actions[i]");
    std::array<double, kActionDim> clipped{};
    for (int i = 0; i < kActionDim; ++i) {
      clipped[i] = FromBits(words[i]);
      if (!(std::fabs(clipped[i]) <= 1.0)) in.Fail("an action lies outside [-1, 1]");
    }
    actions.push_back(clipped);
  }

  const std::array<double, 2> run_xy{FromBits(xy_bits[0]), FromBits(xy_bits[1])};

  std::unique_ptr<FetchPhysics> world;
  Vec3 goal{};
  if (started) {
    Rng rng = episode_rng;
    const EpisodeStart start = DrawEpisodeStart(rng, run_xy);
    world = engine_->NewEpisode(start.object_xy);
    for (const auto& a : actions) Apply(*world, a);
    if (rng.State() != rng_state.State()) in.Fail("its random state does not follow from its episode start");
    goal = start.goal;
  }
  rng_ = rng_state;
  episode_rng_ = episode_rng;
  run_object_xy_ = run_xy;
  world_ = std::move(world);
  goal_ = goal;
  actions_ = std::move(actions);
}

PluginInfo FetchPluginInfo(const FetchTask& task, const std::string& description) {
  return PluginInfo{"env", task.name, description, FetchSchema(task)};
}

GoalEnv::Factory FetchFactory(FetchTask (*make_task)()) {
  return [make_task](const Params& params) -> std::unique_ptr<GoalEnv> {
    return std::make_unique<FetchEnv>(make_task(), params);
  };
}

}  // namespace optionher::fetch
