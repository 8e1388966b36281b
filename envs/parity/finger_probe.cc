// PARITY §5, the PickAndPlace fingers in free space: a[3] = −1 for 3 steps (shut), +1 for 3
// steps (open), −1 for 3 steps (shut again). The statistic is the change of the finger opening
// (mean of the two joints) in each of the opening and closing steps.
#include <fmt/format.h>

#include "envs/parity/probes.h"

namespace optionher::parity {

void ProbeFingers(GoalEnv& env, const ProbeSettings& settings, Recorder& out) {
  const ObservationFields fields(env.spec());
  out.Group("fingers: opening change per step, a[3] = +1 from shut, then −1 from open (free space)");
  env.Reset(settings.seed);
  GoalObs obs = Hold(env, {0.0, 0.0, 0.0, -1.0}, 3).back();
  for (double command : {1.0, -1.0}) {
    for (int step = 1; step <= 3; ++step) {
      const double before = fields.FingerOpening(obs.observation);
      obs = env.Step({0.0, 0.0, 0.0, command}).obs;
      const double change = fields.FingerOpening(obs.observation) - before;
      const char* verb = command > 0 ? "open" : "close";
      out.Scalar(fmt::format("fingers/{}/step={}", verb, step), fmt::format("a[3] = {:+g}, step {}", command, step),
                 "mm", 1000.0 * change, Tolerance::Relative(0.25, 1.0), 1);
    }
  }
}

}  // namespace optionher::parity
