// What every parity probe shares: its settings, the recorder its measurements go to, and the
// small motion helpers (hold an action, place the gripper next to the object).
//
// A probe runs on one engine through the GoalEnv interface and reads only observations. The same
// probe code runs on both engines with the same seeds, so both see the same goals and the same
// open-loop action sequences; where a probe first places the gripper (pushes, strikes) it does
// so closed-loop, and what it measures is the identical action sequence that follows.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/goal_env.h"
#include "envs/parity/observation_fields.h"
#include "envs/parity/parity_table.h"

namespace optionher::parity {

struct ProbeSettings {
  int episodes = 1000;         // random-policy episodes per policy
  int blowup_episodes = 5000;  // FetchPickAndPlace: random episodes per policy for the blow-up check
  uint64_t seed = 0;           // first reset seed of the random episodes; episode e uses seed + e
  nlohmann::json ToJson() const;
};

class Recorder {
 public:
  Recorder& Group(std::string group) {
    group_ = std::move(group);
    return *this;
  }
  void Scalar(std::string id, std::string label, std::string unit, double value, Tolerance tolerance, int digits,
              double standard_error = 0.0);
  void Point(std::string id, std::string label, const Vec3& value, Tolerance tolerance, int digits = 3);
  void Values(std::string id, std::string label, std::string unit, std::vector<double> value, Tolerance tolerance,
              int digits);
  const std::vector<Measurement>& measurements() const { return measurements_; }

 private:
  std::string group_;
  std::vector<Measurement> measurements_;
};

// A family of statistics (one file each): the tasks it applies to and the code that measures it.
struct ProbeFamily {
  const char* name;                 // "pressing", "pushes", ...
  std::vector<std::string> tasks;   // env names it applies to
  void (*run)(GoalEnv& env, const ProbeSettings& settings, Recorder& out);
};

// Every family, in table order.
const std::vector<ProbeFamily>& ProbeFamilies();

// --- motion helpers ------------------------------------------------------------------------

// Full action per 3.1 cm: the gripper's travel per step at |a| = 1 on both engines.
inline constexpr double kTravelPerFullAction = 0.031;

// Steps `action` `steps` times; returns the observation after each step.
std::vector<GoalObs> Hold(GoalEnv& env, const std::vector<double>& action, int steps);

// Lifts the gripper above the object, moves it to `target_xy` and lowers it onto the table
// (closed loop, from `obs`); returns the observation when it rests there. Uses at most
// `max_steps` steps and throws std::runtime_error (naming `what`) when it does not get there.
GoalObs PlaceGripper(GoalEnv& env, GoalObs obs, double target_x, double target_y, int max_steps,
                     const std::string& what);

// "-0.05" → "-0.05", 1 → "1": action values in row ids and labels.
std::string ActionText(double a);

}  // namespace optionher::parity
