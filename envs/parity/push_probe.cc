// PARITY §1 and §5, pushes on FetchPush. The gripper is placed (closed loop) on the table 5 cm
// behind the block's centre on the −x side, then pushes with a = (1, 0, a_z, 0) for 8 steps:
// block travel is the block's xy displacement over those 8 steps. After the a_z = 0 push the
// gripper stops (a = 0 for 10 steps) and the block's further travel is its slide. The off-centre
// push starts 2 cm to the +y side of the centre line; the block's yaw change and travel are
// measured the same way. The high pushes start with the fingertips a little below the block's top
// edge, where a random gripper often meets it: whether the gripper then keeps pushing or is lifted
// over the tipping block depends on how hard the drive holds it against the object's push.
#include <algorithm>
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
// Fingertips 1.85 cm below the grip site; the block's top edge 2.5 cm above its centre.
constexpr double kFingertipBelowGrip = 0.0185;
constexpr double kBlockHalf = 0.025;
constexpr double kHighPushDepths[] = {0.015, 0.007};  // fingertips this far below the top edge
constexpr int kLiftSteps = 10;
constexpr int kSettleSteps = 3;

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

struct HighPush {
  double travel_mm = 0.0;
  double gripper_rise_mm = 0.0;  // highest grip site during the push, above where it started
};

// From the table, the gripper rises (proportionally, then holds still) until its fingertips are
// `depth` below the block's top edge, then pushes with a = (1, 0, 0, 0) for 8 steps.
HighPush RunHighPush(GoalEnv& env, const ProbeSettings& settings, double depth) {
  const ObservationFields fields(env.spec());
  GoalObs obs = env.Reset(settings.seed);
  const Vec3 block = fields.Object(obs.observation);
  obs = PlaceGripper(env, obs, block[0] - kBehind, block[1], kPlacementSteps, "high push");
  const double target_z = block[2] + kBlockHalf - depth + kFingertipBelowGrip;
  for (int i = 0; i < kLiftSteps; ++i) {
    const double dz = target_z - fields.Grip(obs.observation)[2];
    obs = Hold(env, {0.0, 0.0, std::clamp(dz / kTravelPerFullAction, -1.0, 1.0), 0.0}, 1).back();
  }
  obs = Hold(env, {0.0, 0.0, 0.0, 0.0}, kSettleSteps).back();
  const Vec3 start = fields.Object(obs.observation);
  const double grip_start_z = fields.Grip(obs.observation)[2];
  HighPush push;
  double highest = grip_start_z;
  for (const GoalObs& o : Hold(env, {1.0, 0.0, 0.0, 0.0}, kPushSteps)) {
    highest = std::max(highest, fields.Grip(o.observation)[2]);
    obs = o;
  }
  const Vec3 end = fields.Object(obs.observation);
  push.travel_mm = 1000.0 * std::hypot(end[0] - start[0], end[1] - start[1]);
  push.gripper_rise_mm = 1000.0 * (highest - grip_start_z);
  return push;
}

double TravelMm(const Vec3& from, const Vec3& to) { return 1000.0 * std::hypot(to[0] - from[0], to[1] - from[1]); }

}  // namespace

void ProbePushes(GoalEnv& env, const ProbeSettings& settings, Recorder& out) {
  out.Group("pushes: a = (1, 0, a_z, 0) for 8 steps from 5 cm behind the block, on the table");
  Push level{};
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
  for (double depth : kHighPushDepths) {
    const HighPush high = RunHighPush(env, settings, depth);
    const std::string mm = fmt::format("{:g}", 1000.0 * depth);
    out.Scalar(fmt::format("push/high/{}mm/travel", mm),
               fmt::format("high push, fingertips {} mm below the block's top: block travel", mm), "mm",
               high.travel_mm, Tolerance::Relative(0.25), 1);
    out.Scalar(fmt::format("push/high/{}mm/gripper_rise", mm),
               fmt::format("high push, fingertips {} mm below the block's top: gripper rise", mm), "mm",
               high.gripper_rise_mm, Tolerance::Info(), 1);
  }
}

}  // namespace optionher::parity
