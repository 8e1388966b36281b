// PARITY §2–§5 under random policies: "uniform" a ~ U[−1, 1]⁴ and "gauss" a = clip(N(0, 1), −1, 1)
// (what an untrained policy with log-std 0 sends). Episode e is reset with seed + e and the
// actions come from one stream per policy, so both engines see the same goals and actions.
//
// Per episode (observations o₀ … o₅₀):
//   moved        the object differs by more than the env's object_moved_tolerance (any axis)
//                between the first and the last pre-action states o₀ and o₄₉ (the trajectory filter);
//                split into the episodes whose gripper never came within 5 cm and those that moved
//                it by less than 1 mm, since every episode that passes the filter gives relabelled
//                rows, whatever moved the object;
//   within 5 cm  ‖object − grip‖ < 5 cm at some step;
//   off table    the object ends more than 3 cm below where it started;
//   success      ‖achieved − desired‖ ≤ the paper's threshold at the end (7 cm; Slide 20 cm);
//   displacement ‖object₅₀ − object₀‖, over all episodes and over those within 5 cm (what a touch
//                does to the block, apart from how often the gripper gets there);
//   blow-up      the grip site below z 0.38, a jump of more than 0.1 m in one step, or a finger
//                joint more than 2 cm outside its limits [0, 0.05] (MuJoCo's soft limits
//                overshoot by up to ~7 mm).
// Per step, over o₁ … o₅₀: the std of every observation component, and mean |grip velp·dt|
// against mean |grip displacement| (per axis).
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/rng.h"
#include "envs/parity/probes.h"
#include "envs/parity/sample_stats.h"

namespace optionher::parity {

namespace {

constexpr double kBlowupFloorZ = 0.38;
constexpr double kBlowupJump = 0.1;
// MuJoCo's soft joint limits let a finger overshoot [0, 0.05] by up to ~7 mm under the 30 kN/m
// actuator; a blown-up Bullet finger reads −0.3 or +0.3 m.
constexpr double kFingerLow = 0.0 - 0.02, kFingerHigh = 0.05 + 0.02;
constexpr double kNearEdgeX = 1.05;
constexpr double kWithin = 0.05;
constexpr double kOffTableDrop = 0.03;

struct Counts {
  long long episodes = 0;
  long long moved = 0, moved_untouched = 0, moved_under_1mm = 0, within = 0, off_table = 0, success = 0, near_edge = 0;
  long long below_floor = 0, jump = 0, finger_out = 0, blowup = 0;
  // Extremes over every step of every episode (what the blow-up thresholds are set against).
  double lowest_z = INFINITY, largest_jump = 0.0, finger_min = INFINITY, finger_max = -INFINITY;
  std::vector<double> displacement_mm;
  std::vector<double> touched_displacement_mm;  // episodes whose gripper came within 5 cm
  std::vector<RunningMoments> components;
  double abs_velocity_obs = 0.0, abs_displacement = 0.0;
  double goal_x = 0.0, goal_y = 0.0;
};

std::vector<double> DrawAction(Rng& rng, bool gauss) {
  std::vector<double> a(4);
  for (double& x : a) x = gauss ? std::clamp(rng.Normal(), -1.0, 1.0) : rng.Uniform(-1.0, 1.0);
  return a;
}

Counts RunPolicy(GoalEnv& env, const ProbeSettings& settings, bool gauss, int episodes) {
  const ObservationFields fields(env.spec());
  const EnvSpec& spec = env.spec();
  Rng rng = Rng::Stream(settings.seed, gauss ? "parity.random.gauss" : "parity.random.uniform");
  Counts counts;
  counts.components.resize(fields.size());
  for (int e = 0; e < episodes; ++e) {
    std::vector<GoalObs> obs = {env.Reset(settings.seed + static_cast<uint64_t>(e))};
    bool below = false, jump = false, finger = false;
    double closest = INFINITY;
    for (int t = 1; t <= spec.max_episode_steps; ++t) {
      const StepResult r = env.Step(DrawAction(rng, gauss));
      obs.push_back(r.obs);
      const auto& o = r.obs.observation;
      const auto& prev = obs[t - 1].observation;
      for (int i = 0; i < fields.size(); ++i) counts.components[i].Add(o[i]);
      const Vec3 g = fields.Grip(o), g0 = fields.Grip(prev), v = fields.GripVelocityTimesDt(o);
      for (int i = 0; i < 3; ++i) {
        counts.abs_velocity_obs += std::fabs(v[i]);
        counts.abs_displacement += std::fabs(g[i] - g0[i]);
      }
      const double step_length = std::hypot(g[0] - g0[0], g[1] - g0[1], g[2] - g0[2]);
      below |= g[2] < kBlowupFloorZ;
      jump |= step_length > kBlowupJump;
      counts.lowest_z = std::min(counts.lowest_z, g[2]);
      counts.largest_jump = std::max(counts.largest_jump, step_length);
      for (int f = 0; f < 2; ++f) {
        const double q = fields.Finger(o, f);
        finger |= q < kFingerLow || q > kFingerHigh;
        counts.finger_min = std::min(counts.finger_min, q);
        counts.finger_max = std::max(counts.finger_max, q);
      }
      if (fields.has_object()) {
        const Vec3 rel = fields.ObjectRelative(o);
        closest = std::min(closest, std::hypot(rel[0], rel[1], rel[2]));
      }
    }
    const GoalObs& first = obs.front();
    const GoalObs& last = obs.back();
    ++counts.episodes;
    counts.goal_x += last.desired_goal[0];
    counts.goal_y += last.desired_goal[1];
    counts.success += GoalDistance(last.achieved_goal.data(), last.desired_goal.data(), spec.goal_dim) <=
                      spec.paper_success_threshold;
    counts.near_edge += fields.Grip(last.observation)[0] < kNearEdgeX;
    counts.below_floor += below;
    counts.jump += jump;
    counts.finger_out += finger;
    counts.blowup += below || jump || finger;
    if (fields.has_object()) {
      const Vec3 start = fields.Object(first.observation);
      const Vec3 before_last = fields.Object(obs[obs.size() - 2].observation);
      const Vec3 end = fields.Object(last.observation);
      bool moved = false;
      for (int i = 0; i < 3; ++i) moved |= std::fabs(before_last[i] - start[i]) > spec.object_moved_tolerance;
      const double displacement_mm = 1000.0 * std::hypot(end[0] - start[0], end[1] - start[1], end[2] - start[2]);
      counts.moved += moved;
      counts.moved_untouched += moved && closest >= kWithin;
      counts.moved_under_1mm += moved && displacement_mm < 1.0;
      counts.within += closest < kWithin;
      counts.off_table += end[2] < start[2] - kOffTableDrop;
      counts.displacement_mm.push_back(displacement_mm);
      if (closest < kWithin) counts.touched_displacement_mm.push_back(displacement_mm);
    }
  }
  return counts;
}

void RecordPolicy(const Counts& c, const ObservationFields& fields, const EnvSpec& spec, const char* policy,
                  const RandomPolicyRows& rows, Recorder& out) {
  const long long n = c.episodes;
  const auto id = [&](const std::string& what) { return fmt::format("random/{}/{}", policy, what); };
  const auto fraction = [&](const std::string& what, const std::string& label, long long hits) {
    out.Scalar(id(what), label, "", static_cast<double>(hits) / n, Tolerance::Absolute(0.02), 3,
               FractionStandardError(hits, n));
  };
  out.Group(fmt::format("random policy '{}': {} episodes of 50 steps", policy, n));
  out.Values(id("goal_mean_xy"), "mean desired goal xy (the same goals on both engines)", "m",
             {c.goal_x / n, c.goal_y / n}, Tolerance::Distance(1e-9), 4);
  const double steps = static_cast<double>(n) * spec.max_episode_steps * 3;
  out.Scalar(id("velocity/obs_mean_abs"), "mean abs grip velp·dt (obs), per axis and step", "m",
             c.abs_velocity_obs / steps, Tolerance::Info(), 4);
  out.Scalar(id("velocity/displacement_mean_abs"), "mean abs grip displacement, per axis and step", "m",
             c.abs_displacement / steps, Tolerance::Info(), 4);
  out.Scalar(id("velocity/ratio"), "mean abs velp·dt / mean abs displacement", "", c.abs_velocity_obs / c.abs_displacement,
             Tolerance::Relative(0.10), 3);
  fraction("success", fmt::format("chance success (d ≤ {:g} m at the end)", spec.paper_success_threshold), c.success);
  if (rows.near_edge) fraction("near_edge", "gripper ends at x < 1.05 (the table's near edge)", c.near_edge);
  if (fields.has_object()) {
    fraction("moved", fmt::format("object moved > {:g} m (o₀ vs o₄₉)", spec.object_moved_tolerance), c.moved);
    fraction("moved_untouched", "… and the gripper never within 5 cm of the object", c.moved_untouched);
    fraction("moved_under_1mm", "… and the object displaced by less than 1 mm (o₀ vs o₅₀)", c.moved_under_1mm);
    fraction("within_5cm", "gripper within 5 cm of the object at some step", c.within);
    fraction("off_table", "object off the table (ends > 3 cm below its start)", c.off_table);
    const auto& d = c.displacement_mm;
    RunningMoments moments;
    for (double x : d) moments.Add(x);
    out.Scalar(id("displacement/mean"), "object displacement: mean", "mm", moments.mean(),
               Tolerance::Relative(0.30, 1.0), 1, moments.stddev() / std::sqrt(static_cast<double>(n)));
    out.Scalar(id("displacement/p90"), "object displacement: p90", "mm", Quantile(d, 0.9),
               Tolerance::Relative(0.30, 1.0), 1, QuantileStandardError(d, 0.9));
    out.Scalar(id("displacement/p99"), "object displacement: p99", "mm", Quantile(d, 0.99), Tolerance::Info(), 1,
               QuantileStandardError(d, 0.99));
    // Always both rows, so both engines give the same row list; with no episode within 5 cm the
    // statistic does not exist (NaN: not judged when neither engine has it, a failure when one does).
    const auto& touched = c.touched_displacement_mm;
    RunningMoments touched_moments;
    for (double x : touched) touched_moments.Add(x);
    const bool any = !touched.empty();
    out.Scalar(id("displacement/touched_mean"), "object displacement: mean over the episodes within 5 cm", "mm",
               any ? touched_moments.mean() : NAN, Tolerance::Relative(0.30, 1.0), 1,
               any ? touched_moments.stddev() / std::sqrt(static_cast<double>(touched.size())) : 0.0);
    out.Scalar(id("displacement/touched_median"), "object displacement: median over the episodes within 5 cm", "mm",
               any ? Quantile(touched, 0.5) : NAN, Tolerance::Relative(0.30, 1.0), 1,
               any ? QuantileStandardError(touched, 0.5) : 0.0);
  }
  if (rows.blowups) {
    const auto blowup = [&](const std::string& what, const std::string& label, long long hits) {
      out.Scalar(id("blowup/" + what), label, "", static_cast<double>(hits) / n, Tolerance::CandidateZero(), 4,
                 FractionStandardError(hits, n));
    };
    blowup("any", "blow-up episodes (any of the three below)", c.blowup);
    blowup("below_z", "grip site below z 0.38", c.below_floor);
    blowup("jump", "grip site jumps > 0.1 m in one step", c.jump);
    blowup("finger", fmt::format("finger joint outside [{:g}, {:g}]", kFingerLow, kFingerHigh), c.finger_out);
    out.Scalar(id("extreme/lowest_z"), "lowest grip site z of any step", "m", c.lowest_z, Tolerance::Info(), 3);
    out.Scalar(id("extreme/largest_jump"), "largest grip site move in one step", "m", c.largest_jump, Tolerance::Info(),
               3);
    out.Scalar(id("extreme/finger_min"), "smallest finger joint position", "m", c.finger_min, Tolerance::Info(), 4);
    out.Scalar(id("extreme/finger_max"), "largest finger joint position", "m", c.finger_max, Tolerance::Info(), 4);
  }
  out.Group(fmt::format("observation std, random policy '{}' ({} episodes)", policy, n));
  const auto names = fields.ComponentNames();
  for (int i = 0; i < fields.size(); ++i) {
    const double s = c.components[i].stddev();
    out.Scalar(id("std/" + names[i]), names[i], "", s, Tolerance::Relative(0.25, 0.005), 4,
               s / std::sqrt(2.0 * static_cast<double>(n)));
  }
}

}  // namespace

void ProbeRandomPolicies(GoalEnv& env, const ProbeSettings& settings, const RandomPolicyRows& rows, Recorder& out) {
  const ObservationFields fields(env.spec());
  const int episodes = rows.blowups ? std::max(settings.episodes, settings.blowup_episodes) : settings.episodes;
  for (bool gauss : {false, true}) {
    const Counts counts = RunPolicy(env, settings, gauss, episodes);
    RecordPolicy(counts, fields, env.spec(), gauss ? "gauss" : "uniform", rows, out);
  }
}

}  // namespace optionher::parity
