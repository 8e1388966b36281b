// PARITY §2: the velocity in the observation against the motion it reports. a = (1, 0, 0, 0) held
// 4 steps from the start (free space): grip velp·dt (observation, x) against the grip site's
// actual x displacement in that step, on the first step and in steady motion (steps 2–4, summed).
#include <fmt/format.h>

#include "envs/parity/probes.h"

namespace optionher::parity {

void ProbeHeldVelocity(GoalEnv& env, const ProbeSettings& settings, Recorder& out) {
  const ObservationFields fields(env.spec());
  out.Group("velocity observation: a = +x held from the start, grip velp·dt (obs) against the step's displacement");
  std::vector<GoalObs> obs = {env.Reset(settings.seed)};
  for (const auto& o : Hold(env, {1.0, 0.0, 0.0, 0.0}, 4)) obs.push_back(o);
  const auto observed = [&](int t) { return fields.GripVelocityTimesDt(obs[t].observation)[0]; };
  const auto moved = [&](int t) { return fields.Grip(obs[t].observation)[0] - fields.Grip(obs[t - 1].observation)[0]; };
  const double first_obs = observed(1), first_moved = moved(1);
  double steady_obs = 0.0, steady_moved = 0.0;
  for (int t = 2; t <= 4; ++t) {
    steady_obs += observed(t) / 3.0;
    steady_moved += moved(t) / 3.0;
  }
  out.Scalar("velocity/held_x/steady/obs", "steady (steps 2–4): grip velp·dt, x", "m", steady_obs, Tolerance::Info(), 4);
  out.Scalar("velocity/held_x/steady/displacement", "steady (steps 2–4): displacement per step, x", "m", steady_moved,
             Tolerance::Info(), 4);
  out.Scalar("velocity/held_x/steady/ratio", "steady (steps 2–4): obs / displacement", "", steady_obs / steady_moved,
             Tolerance::Relative(0.10), 3);
  out.Scalar("velocity/held_x/first/obs", "first step: grip velp·dt, x", "m", first_obs, Tolerance::Info(), 4);
  out.Scalar("velocity/held_x/first/displacement", "first step: displacement, x", "m", first_moved, Tolerance::Info(),
             4);
  out.Scalar("velocity/held_x/first/ratio", "first step: obs / displacement", "", first_obs / first_moved,
             Tolerance::Relative(0.10), 3);
}

}  // namespace optionher::parity
