// A Fetch task as a GoalEnv: action handling, episodes, reward, snapshots.
//
// The physics comes from the engine the `engine` parameter names (fetch_physics.h), built once
// per env; the task logic here is the same on every engine.
//
// Determinism: every reset starts a fresh world and everything random comes from the env's
// Rng, so an episode is a pure function of (Rng state at its reset, actions since). Snapshot
// stores exactly that, and Restore rebuilds and replays, which continues bit-for-bit.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/goal_env.h"
#include "core/registry.h"
#include "core/rng.h"
#include "envs/fetch/fetch_settings.h"
#include "envs/fetch/fetch_task.h"
#include "envs/fetch/fetch_physics.h"

namespace optionher::fetch {

inline constexpr int kActionDim = 4;  // dx, dy, dz (×5 cm), finger opening change
inline constexpr int kMaxEpisodeSteps = 50;
inline constexpr double kDistanceThreshold = 0.05;

class FetchEnv : public GoalEnv {
 public:
  FetchEnv(FetchTask task, const Params& params);

  const EnvSpec& spec() const override { return spec_; }
  GoalObs Reset(std::optional<uint64_t> seed = std::nullopt) override;
  StepResult Step(const std::vector<double>& action) override;
  nlohmann::json Snapshot() const override;
  void Restore(const nlohmann::json& snapshot) override;
  int elapsed_steps() const override { return static_cast<int>(actions_.size()); }

  const FetchTask& task() const { return task_; }
  const FetchSettings& settings() const { return settings_; }
  // The current episode's scene and goal; throws std::logic_error before the first Reset.
  const FetchPhysics& world() const;
  const Vec3& goal() const { return goal_; }

 private:
  struct EpisodeStart {
    std::array<double, 2> object_xy{};
    Vec3 goal{};
  };
  EpisodeStart DrawEpisodeStart(Rng& rng, const std::array<double, 2>& run_object_xy) const;
  void Apply(FetchPhysics& world, const std::array<double, kActionDim>& clipped) const;
  GoalObs Observe() const;

  FetchTask task_;
  FetchSettings settings_;
  EnvSpec spec_;
  Rng rng_;
  std::array<double, 2> run_object_xy_{};            // object_placement: per_run
  Rng episode_rng_;                                  // rng_ as it was when this episode began
  std::unique_ptr<FetchEngine> engine_;              // declared before world_: outlives it
  std::unique_ptr<FetchPhysics> world_;              // null until the first Reset
  Vec3 goal_{};
  std::vector<std::array<double, kActionDim>> actions_;  // clipped actions of this episode
};

// Registration helpers for the task plugins.
PluginInfo FetchPluginInfo(const FetchTask& task, const std::string& description);
GoalEnv::Factory FetchFactory(FetchTask (*make_task)());

}  // namespace optionher::fetch
