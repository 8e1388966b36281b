// PARITY §5, Slide strikes. The gripper is placed (closed loop) on the table 5 cm behind the
// puck on the −x side and waits 3 steps; then a = (a_x, 0, 0, 0) for 1 or 3 steps, then a = 0 to
// the end of the episode. The statistic is the puck's xy travel from the strike to the end.
#include <cmath>

#include <fmt/format.h>

#include "envs/parity/probes.h"

namespace optionher::parity {

namespace {

constexpr double kBehind = 0.05;
constexpr int kPlacementSteps = 25;
constexpr int kWaitSteps = 3;

}  // namespace

void ProbeSlideStrikes(GoalEnv& env, const ProbeSettings& settings, Recorder& out) {
  const ObservationFields fields(env.spec());
  out.Group("Slide strikes: a = (a_x, 0, 0, 0) for 1 or 3 steps from 5 cm behind the puck, then a = 0");
  for (int strike_steps : kStrikeSteps) {
    for (double ax : kStrikeSpeeds) {
      const std::string what = fmt::format("strike a_x = {} for {} steps", ActionText(ax), strike_steps);
      GoalObs obs = env.Reset(settings.seed);
      const Vec3 puck = fields.Object(obs.observation);
      obs = PlaceGripper(env, obs, puck[0] - kBehind, puck[1], kPlacementSteps, what);
      obs = Hold(env, {0.0, 0.0, 0.0, 0.0}, kWaitSteps).back();
      const Vec3 start = fields.Object(obs.observation);
      Hold(env, {ax, 0.0, 0.0, 0.0}, strike_steps);
      obs = Hold(env, {0.0, 0.0, 0.0, 0.0}, env.spec().max_episode_steps - env.elapsed_steps()).back();
      const Vec3 end = fields.Object(obs.observation);
      out.Scalar(fmt::format("strike/ax={}/steps={}", ActionText(ax), strike_steps),
                 fmt::format("a_x = {} for {} step{}: puck travel", ActionText(ax), strike_steps,
                             strike_steps == 1 ? "" : "s"),
                 "mm", 1000.0 * std::hypot(end[0] - start[0], end[1] - start[1]), Tolerance::Relative(0.30), 1);
    }
  }
}

}  // namespace optionher::parity
