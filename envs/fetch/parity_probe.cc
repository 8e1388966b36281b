#include "envs/fetch/parity_probe.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "core/goal_env.h"
#include "core/rng.h"
#include "envs/fetch/fetch_env.h"
#include "envs/fetch/fetch_geometry.h"
#include "envs/fetch/scripted_policy.h"
#include "envs/fetch_pick_and_place/fetch_pick_and_place.h"
#include "envs/fetch_push/fetch_push.h"
#include "envs/fetch_reach/fetch_reach.h"

namespace optionher::fetch::probe {

namespace {

// A finger joint further than this outside its range [0, 0.05] m counts as a blow-up.
constexpr double kFingerSlack = 0.005;

FetchSettings Settings(const FetchTask& task, const Json& params) {
  return ParseFetchSettings(Params(ResolveParams(FetchSchema(task), params, task.name)), task);
}

std::vector<double> Sample(Rng& rng, Policy policy) {
  std::vector<double> a(4);
  for (double& x : a) x = policy == Policy::kUniform ? rng.Uniform(-1.0, 1.0) : std::clamp(rng.Normal(), -1.0, 1.0);
  return a;
}

}  // namespace

ProbeWorld::ProbeWorld(const FetchTask& task, const std::array<double, 2>& object_xy, const Json& params)
    : task_(task), settings_(Settings(task, params)), world_(std::make_unique<FetchWorld>(task_, settings_, object_xy)) {}

void ProbeWorld::Act(const std::array<double, 4>& action) {
  const double scale = settings_.drive_gain * geometry::kActionScale;
  world_->Step({action[0] * scale, action[1] * scale, action[2] * scale}, task_.block_gripper ? 0.0 : action[3]);
}

double PressLateralSpeed(double a_y, double a_z, const Json& params) {
  // The block far away, out of the gripper's path.
  ProbeWorld w(FetchPushTask(), {1.25, 0.45}, params);
  std::vector<double> y{w.grip()[1]};
  for (int t = 1; t <= 10; ++t) {
    w.Act({0, a_y, a_z, 0});
    y.push_back(w.grip()[1]);
  }
  return (y[10] - y[2]) / 8.0 * 1000.0;
}

namespace {

// The push start 15 cm back from the task's start, so that a push stays on the table and inside
// the reach; the block's centre is 4.5 cm ahead of the grip site (5 mm in front of the fingers).
Vec3 PushStart(const FetchTask& task) { return Add(task.initial_grip, {-0.15, 0, 0}); }

// Gets the gripper to `start` round the block (sideways, back, sideways). Without `grip_z` the
// fingertips stay on the table (a_z = 0); with it the grip site is held at that height.
void WalkRoundTheBlock(ProbeWorld& w, const FetchTask& task, const Vec3& start, std::optional<double> grip_z) {
  for (const Vec3& waypoint : {Add(task.initial_grip, {0, 0.09, 0}), Add(start, {0, 0.09, 0}), start}) {
    const Vec3 to{waypoint[0], waypoint[1], grip_z.value_or(waypoint[2])};
    for (int t = 0; t < 12; ++t) {
      const auto a = MoveBy(Sub(to, w.grip()));
      w.Act({a[0], a[1], grip_z ? a[2] : 0.0, 0});
    }
  }
}

}  // namespace

double CentredPushTravel(double a_z, const Json& params) {
  const FetchTask task = FetchPushTask();
  const Vec3 start = PushStart(task);
  ProbeWorld w(task, {start[0] + 0.045, start[1]}, params);
  WalkRoundTheBlock(w, task, start, std::nullopt);
  const Vec3 block0 = w.world().ObjectPosition();
  for (int t = 0; t < 8; ++t) w.Act({1, 0, a_z, 0});
  for (int t = 0; t < 10; ++t) w.Act({0, 0, 0, 0});
  return NormXY(Sub(w.world().ObjectPosition(), block0)) * 1000.0;
}

HighPushResult HighPush(double depth, const Json& params) {
  const FetchTask task = FetchPushTask();
  const Vec3 start = PushStart(task);
  ProbeWorld w(task, {start[0] + 0.045, start[1]}, params);
  const double top = task.object_rest_z + geometry::kBlockHalfSize;
  const double fingertip_below_grip = geometry::kFingerHalfExtents[0] - geometry::kGripSiteX;
  WalkRoundTheBlock(w, task, start, top - depth + fingertip_below_grip);
  const Vec3 block0 = w.world().ObjectPosition();
  const double z0 = w.grip()[2];
  HighPushResult out;
  for (int t = 0; t < 8; ++t) {
    w.Act({1, 0, 0, 0});
    out.rise_mm = std::max(out.rise_mm, 1000.0 * (w.grip()[2] - z0));
  }
  out.travel_mm = NormXY(Sub(w.world().ObjectPosition(), block0)) * 1000.0;
  return out;
}

std::vector<std::array<double, 2>> HeldVelocityRatio(int steps, const Json& params) {
  ProbeWorld w(FetchReachTask(), {0, 0}, params);
  std::vector<std::array<double, 2>> out;
  for (int t = 0; t < steps; ++t) {
    const double x0 = w.grip()[0];
    w.Act({1, 0, 0, 0});
    out.push_back({w.world().GripSiteVelocity()[0] * geometry::kControlPeriod, w.grip()[0] - x0});
  }
  return out;
}

RandomPolicyStats RunRandomPolicy(const std::string& env_name, Policy policy, int episodes, uint64_t seed,
                                  const Json& params) {
  auto env = MakeEnv(env_name, params);
  const EnvSpec& spec = env->spec();
  Rng rng = Rng::Stream(seed, "parity.actions");
  RandomPolicyStats s;
  s.episodes = episodes;
  std::vector<double> sum(spec.obs_dim, 0.0), sum2(spec.obs_dim, 0.0);
  long long samples = 0, vel_samples = 0;
  std::vector<double> displacement;
  int moved = 0, near = 0, off = 0, success = 0;
  for (int e = 0; e < episodes; ++e) {
    GoalObs obs = env->Reset(seed * 100000 + e);
    const ObsView start(obs);
    bool blew = false, was_near = false;
    for (int t = 0; t < spec.max_episode_steps; ++t) {
      const ObsView before(obs);
      obs = env->Step(Sample(rng, policy)).obs;
      const ObsView now(obs);
      for (int i = 0; i < spec.obs_dim; ++i) {
        sum[i] += obs.observation[i];
        sum2[i] += obs.observation[i] * obs.observation[i];
      }
      ++samples;
      for (int k = 0; k < 3; ++k) {
        s.mean_abs_grip_vel_obs += std::fabs(now.grip_velocity[k] * geometry::kControlPeriod);
        s.mean_abs_grip_disp += std::fabs(now.grip[k] - before.grip[k]);
        ++vel_samples;
      }
      const bool low = now.grip[2] < 0.38, jump = Norm(Sub(now.grip, before.grip)) > 0.1;
      const bool fingers_out = std::min(now.fingers[0], now.fingers[1]) < -kFingerSlack ||
                               std::max(now.fingers[0], now.fingers[1]) > geometry::kFingerTravel + kFingerSlack;
      if (low || jump || fingers_out) {
        if (!blew) s.blowup_reasons[low ? 0 : jump ? 1 : 2]++;
        blew = true;
      }
      if (spec.has_object && Norm(Sub(now.object, now.grip)) < 0.05) was_near = true;
    }
    const ObsView end(obs);
    s.blowups += blew;
    if (spec.has_object) {
      const double d = NormXY(Sub(end.object, start.object));
      displacement.push_back(Norm(Sub(end.object, start.object)));
      moved += d > spec.object_moved_tolerance;
      near += was_near;
      off += end.object[2] < 0.39;
    }
    success += Norm(Sub(spec.has_object ? end.object : end.grip, end.goal)) < spec.paper_success_threshold;
  }
  s.obs_std.resize(spec.obs_dim);
  for (int i = 0; i < spec.obs_dim; ++i) {
    const double mean = sum[i] / samples;
    s.obs_std[i] = std::sqrt(std::max(0.0, sum2[i] / samples - mean * mean));
  }
  s.mean_abs_grip_vel_obs /= vel_samples;
  s.mean_abs_grip_disp /= vel_samples;
  s.moved_fraction = static_cast<double>(moved) / episodes;
  s.near_fraction = static_cast<double>(near) / episodes;
  s.off_table_fraction = static_cast<double>(off) / episodes;
  s.success_fraction = static_cast<double>(success) / episodes;
  if (!displacement.empty()) {
    std::sort(displacement.begin(), displacement.end());
    s.displacement_p90 = displacement[static_cast<size_t>(0.9 * (displacement.size() - 1))];
  }
  return s;
}

Vec3 ConstantActionEnd(const std::string& env_name, const std::array<double, 4>& action, int steps,
                       const Json& params) {
  auto env = MakeEnv(env_name, params);
  GoalObs obs = env->Reset(0);
  for (int t = 0; t < steps; ++t) obs = env->Step({action[0], action[1], action[2], action[3]}).obs;
  return ObsView(obs).grip;
}

std::vector<double> FingerSequence(double command, int steps, const Json& params) {
  ProbeWorld w(FetchPickAndPlaceTask(), {1.2, 0.6}, params);
  if (command < 0) {
    for (int t = 0; t < 3; ++t) w.Act({0, 0, 0, 1});
  }
  std::vector<double> out;
  for (int t = 0; t < steps; ++t) {
    w.Act({0, 0, 0, command});
    out.push_back(w.world().FingerPositions()[0]);
  }
  return out;
}

}  // namespace optionher::fetch::probe
