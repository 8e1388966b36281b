// PARITY §1 and §5, pushes on FetchPush. The gripper is placed (closed loop) on the table 5 cm
// behind the block's centre on the −x side, then pushes with a = (1, 0, a_z, 0) for 8 steps:
// block travel is the block's xy displacement over those 8 steps. After the a_z = 0 push the
// gripper stops (a = 0 for 10 steps) and the block's further travel is its slide. The off-centre
// push starts 2 cm to the +y side of the centre line; the block's yaw change and travel are
// measured the same way. The high pushes start with the fingertips a little below the block's top
// edge, where a random gripper often meets it: whether the gripper then keeps pushing or is lifted
// over the tipping block depends on how hard the drive holds it against the object's push. The
// slow approaches measure where the grip site is when a contact first moves the block, from the
// side and from above (RunApproach, RunPressOnTop).
#include <algorithm>
#include <cmath>
#include <tuple>
#include <vector>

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
// The slow approaches: from 7 cm away on the table at a = 0.1 (about 3 mm per step) until the
// block has moved 0.5 mm; from 10 cm above the block's centre down at a_z = −0.3 for 15 steps.
constexpr double kApproachFrom = 0.07;
constexpr double kApproachSpeed = 0.1;
constexpr double kFirstMove = 0.0005;
constexpr int kApproachPlacementSteps = 34;  // leaves 16 steps (5 cm at a = 0.1) of the episode's 50
constexpr int kApproachSteps = 16;
constexpr double kAbove = 0.10;
constexpr double kDescentSpeed = -0.3;
constexpr int kHoverSteps = 20;
constexpr int kDescentSteps = 15;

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

struct Contact {
  double distance_mm = NAN;  // grip site to block centre, xy, when the block first moved
  double height_mm = NAN;    // grip site above the block's centre then
};

// Where the gripper is when it first moves the block, approaching its centre along (dx, dy)
// slowly on the table (NaN if it has not moved it by the episode's end): how close the grip site
// gets to the block's centre before a contact, which decides how often a wandering gripper counts
// as "within 5 cm" and how often it moves the block.
Contact RunApproach(GoalEnv& env, const ProbeSettings& settings, double dx, double dy) {
  const ObservationFields fields(env.spec());
  GoalObs obs = env.Reset(settings.seed);
  const Vec3 block = fields.Object(obs.observation);
  obs = PlaceGripper(env, obs, block[0] - kApproachFrom * dx, block[1] - kApproachFrom * dy, kApproachPlacementSteps,
                     "slow approach");
  const Vec3 start = fields.Object(obs.observation);
  const int steps = std::min(kApproachSteps, env.spec().max_episode_steps - env.elapsed_steps());
  for (const GoalObs& o : Hold(env, {kApproachSpeed * dx, kApproachSpeed * dy, 0.0, 0.0}, steps)) {
    const Vec3 now = fields.Object(o.observation);
    if (std::hypot(now[0] - start[0], now[1] - start[1], now[2] - start[2]) > kFirstMove) {
      const Vec3 grip = fields.Grip(o.observation);
      return {1000.0 * std::hypot(grip[0] - now[0], grip[1] - now[1]), 1000.0 * (grip[2] - now[2])};
    }
  }
  return {};
}

struct PressOnTop {
  double height_mm = 0.0;  // grip site above the block's centre at the end
  double sink_mm = 0.0;    // how far the block's centre has gone down from where it rested
};

// The gripper comes down onto the block's top from above and keeps pressing (15 steps at
// a_z = −0.3 from 10 cm above the centre, about 9 of them on the block): where the grip site
// ends above the block's centre (a gripper resting there is within 5 cm of the centre only if it
// sits low), and how far the press pushes the block into the table (the reference's soft
// block–table contact gives way under the weld's pull; the block pops back up when released).
PressOnTop RunPressOnTop(GoalEnv& env, const ProbeSettings& settings) {
  const ObservationFields fields(env.spec());
  GoalObs obs = env.Reset(settings.seed);
  const Vec3 block = fields.Object(obs.observation);
  const auto towards = [&](const Vec3& target, double az) {
    const Vec3 g = fields.Grip(obs.observation);
    std::vector<double> a(4, 0.0);
    for (int i = 0; i < 2; ++i) a[i] = std::clamp((target[i] - g[i]) / kTravelPerFullAction, -1.0, 1.0);
    a[2] = std::isnan(az) ? std::clamp((target[2] - g[2]) / kTravelPerFullAction, -1.0, 1.0) : az;
    obs = Hold(env, a, 1).back();
  };
  const Vec3 hover{block[0], block[1], block[2] + kAbove};
  for (int i = 0; i < kHoverSteps; ++i) towards(hover, NAN);
  for (int i = 0; i < kDescentSteps; ++i) towards(hover, kDescentSpeed);
  const Vec3 end = fields.Object(obs.observation);
  return {1000.0 * (fields.Grip(obs.observation)[2] - end[2]), 1000.0 * (block[2] - end[2])};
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
  out.Group("slow approaches: how close the grip site comes to the block's centre before it moves the block");
  for (const auto& [dx, dy, name] : {std::tuple{1.0, 0.0, "+x"}, {-1.0, 0.0, "-x"}, {0.0, 1.0, "+y"}, {0.0, -1.0, "-y"}}) {
    const Contact c = RunApproach(env, settings, dx, dy);
    out.Scalar(fmt::format("approach/{}/distance", name),
               fmt::format("approach along {} at a = 0.1: grip–block centre distance (xy) at the first move", name),
               "mm", c.distance_mm, Tolerance::Absolute(3.0), 1);
    out.Scalar(fmt::format("approach/{}/height", name),
               fmt::format("approach along {} at a = 0.1: grip site above the block centre then", name), "mm",
               c.height_mm, Tolerance::Info(), 1);
  }
  const PressOnTop press = RunPressOnTop(env, settings);
  out.Scalar("approach/from_above/height",
             "from 10 cm above the block, 15 steps at a_z = −0.3: grip site above the block centre", "mm",
             press.height_mm, Tolerance::Absolute(3.0), 1);
  out.Scalar("approach/from_above/block_sink",
             "from 10 cm above the block, 15 steps at a_z = −0.3: block pushed into the table", "mm",
             press.sink_mm, Tolerance::Relative(0.30, 1.0), 1);
}

}  // namespace optionher::parity
