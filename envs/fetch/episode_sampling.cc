#include "envs/fetch/episode_sampling.h"

#include <cmath>

namespace optionher::fetch {

namespace {
constexpr double kMaxGoalLift = 0.45;
}  // namespace

std::array<double, 2> SampleObjectXY(Rng& rng, const FetchTask& task) {
  const double gx = task.initial_grip[0];
  const double gy = task.initial_grip[1];
  std::array<double, 2> xy{gx, gy};
  while (std::hypot(xy[0] - gx, xy[1] - gy) < kMinObjectGripperDistance) {
    xy[0] = gx + rng.Uniform(-task.obj_range, task.obj_range);
    xy[1] = gy + rng.Uniform(-task.obj_range, task.obj_range);
  }
  return xy;
}

Vec3 SampleGoal(Rng& rng, const FetchTask& task) {
  Vec3 goal{};
  for (int i = 0; i < 3; ++i) {
    goal[i] = task.initial_grip[i] + rng.Uniform(-task.target_range, task.target_range) + task.target_offset[i];
  }
  if (HasObject(task)) {
    goal[2] = task.object_rest_z;
    if (task.target_in_the_air && rng.Uniform() < 0.5) goal[2] += rng.Uniform(0.0, kMaxGoalLift);
  }
  return goal;
}

}  // namespace optionher::fetch
