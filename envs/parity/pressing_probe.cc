// PARITY §1: lateral speed while pressing on the table. From FetchPush's start (fingertips on
// the table), a = (0, a_y, a_z, 0) held 10 steps; the statistic is the grip site's mean y speed
// over steps 3–10, (y₁₀ − y₂) / 8, in mm per step.
#include <fmt/format.h>

#include "envs/parity/probes.h"

namespace optionher::parity {

void ProbePressing(GoalEnv& env, const ProbeSettings& settings, Recorder& out) {
  const ObservationFields fields(env.spec());
  out.Group("pressing on the table: grip y speed, steps 3–10 of a = (0, a_y, a_z, 0) held from the Push start");
  for (double ay : kPressingLateral) {
    for (double az : kPressingDown) {
      env.Reset(settings.seed);
      const auto obs = Hold(env, {0.0, ay, az, 0.0}, 10);
      const double speed = (fields.Grip(obs[9].observation)[1] - fields.Grip(obs[1].observation)[1]) / 8.0;
      out.Scalar(fmt::format("pressing/ay={}/az={}", ActionText(ay), ActionText(az)),
                 fmt::format("a_y = {}, a_z = {}", ActionText(ay), ActionText(az)), "mm/step", 1000.0 * speed,
                 Tolerance::Relative(0.25), 1);
    }
  }
}

}  // namespace optionher::parity
