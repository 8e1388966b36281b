// The statistics that compare this Fetch physics with the reference's (MuJoCo) — test code only.
// Each drives a FetchWorld or a FetchEnv with fixed or seeded random actions, as the reference
// measurements did, and returns plain numbers that the tests compare with the reference's.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "envs/fetch/fetch_settings.h"
#include "envs/fetch/fetch_task.h"
#include "envs/fetch/fetch_world.h"
#include "envs/fetch/vec3.h"

namespace optionher::fetch::probe {

// A world with the default settings (or `params`) and the action mapping of FetchEnv.
class ProbeWorld {
 public:
  ProbeWorld(const FetchTask& task, const std::array<double, 2>& object_xy, const Json& params = Json::object());
  void Act(const std::array<double, 4>& action);
  FetchWorld& world() { return *world_; }
  Vec3 grip() const { return world_->GripSitePosition(); }

 private:
  FetchTask task_;
  FetchSettings settings_;
  std::unique_ptr<FetchWorld> world_;
};

// PARITY §1: mean grip-site y speed (mm per step) over steps 3–10 of (0, a_y, a_z, 0) held from
// the Push start (fingertips on the table).
double PressLateralSpeed(double a_y, double a_z, const Json& params = Json::object());

// PARITY §1/§5: block travel (mm) of a centred push a = (1, 0, a_z, 0) held 8 steps, the block
// starting just in front of the fingers; measured after 10 more idle steps.
double CentredPushTravel(double a_z, const Json& params = Json::object());

// A centred push a = (1, 0, 0, 0) held 8 steps, as CentredPushTravel's but with the fingertips
// `depth` below the block's top edge: the block's travel (mm) and how far the grip site rose above
// its start during the push (mm; the tipping block lifts a gripper that does not hold against it).
struct HighPushResult {
  double travel_mm = 0.0;
  double rise_mm = 0.0;
};
HighPushResult HighPush(double depth, const Json& params = Json::object());

// PARITY §2: (obs grip velocity × dt, actual displacement) per step of a = +x held on Reach.
std::vector<std::array<double, 2>> HeldVelocityRatio(int steps, const Json& params = Json::object());

enum class Policy { kUniform, kGauss };

struct RandomPolicyStats {
  int episodes = 0;
  std::vector<double> obs_std;          // per observation component
  double mean_abs_grip_vel_obs = 0.0;   // mean |grip velp·dt| over steps and axes
  double mean_abs_grip_disp = 0.0;      // mean |grip displacement| per step and axis
  int blowups = 0;                      // grip z < 0.38, a jump > 0.1 m, fingers out of range
  std::array<int, 3> blowup_reasons{};  // first sign seen: low, jump, fingers
  double moved_fraction = 0.0;          // object moved more than the task's tolerance
  double near_fraction = 0.0;           // gripper within 5 cm of the object at some step
  double off_table_fraction = 0.0;      // object below the table top at the end
  double success_fraction = 0.0;        // final distance below the paper threshold
  double displacement_p90 = 0.0;        // object displacement (m), 90th percentile
};

RandomPolicyStats RunRandomPolicy(const std::string& env_name, Policy policy, int episodes, uint64_t seed,
                                  const Json& params = Json::object());

// PARITY §4: grip site after `steps` of a constant action from the task's start.
Vec3 ConstantActionEnd(const std::string& env_name, const std::array<double, 4>& action, int steps,
                       const Json& params = Json::object());

// PARITY §3: finger openings after each of `steps` steps of a[3] = `command`, starting from shut
// (command > 0) or from fully open (command < 0; opened first with 3 steps of +1).
std::vector<double> FingerSequence(double command, int steps, const Json& params = Json::object());

}  // namespace optionher::fetch::probe
