// PARITY §1 and §5, pushes on FetchPush. The gripper is placed (closed loop) on the table 5 cm
// behind the block's centre on the −x side, then pushes with a = (1, 0, a_z, 0) for 8 steps:
// block travel is the block's xy displacement over those 8 steps. After the a_z = 0 push the
// gripper stops (a = 0 for 10 steps) and the block's further travel is its slide. The off-centre
// push starts 2 cm to the +y side of the centre line; the block's yaw change and travel are
// measured the same way.
#include <cmath>

#include <fmt/format.h>

#include "envs/parity/probes.h"

namespace optionher::parity {

namespace {

constexpr double kBehind = 0.05;     // grip site to block centre along x at the start of a push
constexpr double kOffCentre = 0.02;  // y offset of the off-centre push
constexpr int kPushSteps = 8;
constexpr int kSlideSteps = 10;
constexpr int kPlacementSteps = 30;

struct Push {
  Vec3 block_start, block_end, block_after_stop;
  double yaw_change = 0.0;
};

Push RunPush(GoalEnv& env, const ProbeSettings& settings, double offset_y, double az, const std::string& what) {
  const ObservationFields fields(env.spec());
  GoalObs obs = env.Reset(settings.seed);
  const Vec3 block = fields.Object(obs.observation);
  obs = PlaceGripper(env, obs, block[0] - kBehind, block[1] + offset_y, kPlacementSteps, what);
  Push push;
  push.block_start = fields.Object(obs.observation);
  const double yaw_start = fields.ObjectYaw(obs.observation);
  obs = Hold(env, {1.0, 0.0, az, 0.0}, kPushSteps).back();
  push.block_end = fields.Object(obs.observation);
  push.yaw_change = fields.ObjectYaw(obs.observation) - yaw_start;
  push.block_after_stop = fields.Object(Hold(env, {0.0, 0.0, 0.0, 0.0}, kSlideSteps).back().observation);
  return push;
}

double TravelMm(const Vec3& from, const Vec3& to) { return 1000.0 * std::hypot(to[0] - from[0], to[1] - from[1]); }

}  // namespace

void ProbePushes(GoalEnv& env, const ProbeSettings& settings, Recorder& out) {
  out.Group("pushes: a = (1, 0, a_z, 0) for 8 steps from 5 cm behind the block, on the table");
  Push level;
  for (double az : kPushDown) {
    const Push push = RunPush(env, settings, 0.0, az, fmt::format("centred push at a_z = {}", ActionText(az)));
    if (az == 0.0) level = push;
    out.Scalar(fmt::format("push/centred/az={}/travel", ActionText(az)),
               fmt::format("centred push, a_z = {}: block travel", ActionText(az)), "mm",
               TravelMm(push.block_start, push.block_end), Tolerance::Relative(0.25), 1);
  }
  out.Scalar("push/centred/az=0/slide_after_stop", "centred push, a_z = 0: block slide in 10 steps after a = 0",
             "mm", TravelMm(level.block_end, level.block_after_stop), Tolerance::Relative(0.30, 1.0), 1);
  const Push off = RunPush(env, settings, kOffCentre, 0.0, "off-centre push");
  out.Scalar("push/off_centre/yaw", "push 2 cm off centre (+y), a_z = 0: block yaw change", "rad", off.yaw_change,
             Tolerance::Relative(0.30, 0.01), 3);
  out.Scalar("push/off_centre/travel", "push 2 cm off centre (+y), a_z = 0: block travel", "mm",
             TravelMm(off.block_start, off.block_end), Tolerance::Relative(0.30), 1);
}

}  // namespace optionher::parity
