// PARITY §1: lateral speed while pressing on the table. From FetchPush's start (fingertips on
// the table), a = (0, a_y, a_z, 0) held 10 steps; the statistic is the grip site's mean y speed
// over steps 3–10, (y₁₀ − y₂) / 8, in mm per step. With a_y = 0.5 the grip site's height above
// the table top after step 10 is recorded too: how deep a press sinks the fingertips into the
// table (the reference's contacts are soft, so pressing harder sinks them deeper).
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "envs/parity/probes.h"

namespace optionher::parity {

namespace {
constexpr double kTableTop = 0.4;
}  // namespace

void ProbePressing(GoalEnv& env, const ProbeSettings& settings, Recorder& out) {
  const ObservationFields fields(env.spec());
  std::vector<std::pair<double, double>> heights;  // (a_z, grip site above the table at step 10)
  out.Group("pressing on the table: grip y speed, steps 3–10 of a = (0, a_y, a_z, 0) held from the Push start");
  for (double ay : kPressingLateral) {
    for (double az : kPressingDown) {
      env.Reset(settings.seed);
      const auto obs = Hold(env, {0.0, ay, az, 0.0}, 10);
      const double speed = (fields.Grip(obs[9].observation)[1] - fields.Grip(obs[1].observation)[1]) / 8.0;
      out.Scalar(fmt::format("pressing/ay={}/az={}", ActionText(ay), ActionText(az)),
                 fmt::format("a_y = {}, a_z = {}", ActionText(ay), ActionText(az)), "mm/step", 1000.0 * speed,
                 Tolerance::Relative(0.25), 1);
      if (ay == kPressingLateral[0]) heights.emplace_back(az, fields.Grip(obs[9].observation)[2] - kTableTop);
    }
  }
  out.Group("pressing on the table: grip site height above the table top after 10 steps of a = (0, 0.5, a_z, 0)");
  for (const auto& [az, height] : heights) {
    out.Scalar(fmt::format("pressing/height/az={}", ActionText(az)), fmt::format("a_z = {}", ActionText(az)), "mm",
               1000.0 * height, Tolerance::Absolute(2.0), 1);
  }
}

}  // namespace optionher::parity
