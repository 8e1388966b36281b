#include "envs/parity/probe.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace optionher::parity {

nlohmann::json ProbeSettings::ToJson() const {
  return {{"episodes", episodes}, {"blowup_episodes", blowup_episodes}, {"seed", seed}};
}

void Recorder::Scalar(std::string id, std::string label, std::string unit, double value, Tolerance tolerance,
                      int digits, double standard_error) {
  measurements_.push_back(Measurement{std::move(id), group_, std::move(label), std::move(unit), {value}, tolerance,
                                      digits, standard_error});
}

void Recorder::Point(std::string id, std::string label, const Vec3& value, Tolerance tolerance, int digits) {
  measurements_.push_back(Measurement{std::move(id), group_, std::move(label), "m",
                                      {value[0], value[1], value[2]}, tolerance, digits, 0.0});
}

void Recorder::Values(std::string id, std::string label, std::string unit, std::vector<double> value,
                      Tolerance tolerance, int digits) {
  measurements_.push_back(Measurement{std::move(id), group_, std::move(label), std::move(unit), std::move(value),
                                      tolerance, digits, 0.0});
}

std::vector<GoalObs> Hold(GoalEnv& env, const std::vector<double>& action, int steps) {
  std::vector<GoalObs> out;
  for (int i = 0; i < steps; ++i) out.push_back(env.Step(action).obs);
  return out;
}

namespace {

std::vector<double> Towards(const Vec3& from, const Vec3& to) {
  std::vector<double> a(4, 0.0);
  for (int i = 0; i < 3; ++i) a[i] = std::clamp((to[i] - from[i]) / kTravelPerFullAction, -1.0, 1.0);
  return a;
}

}  // namespace

GoalObs PlaceGripper(GoalEnv& env, GoalObs obs, double target_x, double target_y, int max_steps,
                     const std::string& what) {
  const ObservationFields fields(env.spec());
  // Fingertips 1.85 cm below the grip site; 2.5 cm of clearance over a 5 cm block (4 cm puck).
  const double hover_z = (fields.has_object() ? fields.Object(obs.observation)[2] : 0.425) + 0.075;
  int steps = 0;
  const auto step = [&](const std::vector<double>& a) {
    if (++steps > max_steps) {
      throw std::runtime_error(fmt::format("parity: {}: the gripper did not reach ({:.3f}, {:.3f}) on the table "
                                           "within {} steps",
                                           what, target_x, target_y, max_steps));
    }
    obs = env.Step(a).obs;
  };
  // Up, over, down: each phase until within 3 mm (the proportional action slows down near it).
  for (Vec3 g = fields.Grip(obs.observation); g[2] < hover_z - 0.003; g = fields.Grip(obs.observation)) {
    step(Towards(g, {g[0], g[1], hover_z}));
  }
  for (Vec3 g = fields.Grip(obs.observation); std::hypot(g[0] - target_x, g[1] - target_y) > 0.003;
       g = fields.Grip(obs.observation)) {
    step(Towards(g, {target_x, target_y, hover_z}));
  }
  // Down at full speed until the table stops the fingertips (less than 1 mm in a step).
  double z = fields.Grip(obs.observation)[2];
  for (;;) {
    step({0.0, 0.0, -1.0, 0.0});
    const double next = fields.Grip(obs.observation)[2];
    if (z - next < 0.001) break;
    z = next;
  }
  return obs;
}

std::string ActionText(double a) { return fmt::format("{:g}", a); }

}  // namespace optionher::parity
