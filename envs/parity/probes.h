// The parity probes, one file per family of PARITY.md statistics. Each records its rows, with
// the tolerances of docs/ENVS.md (the parity table), into a Recorder.
#pragma once

#include "envs/parity/probe.h"

namespace optionher::parity {

// §1 pressing_probe.cc (FetchPush): a_y × a_z grid, grip y speed over steps 3–10 (±25 %), and at
// a_y = 0.5 the grip site's height above the table top after step 10 (±2 mm).
inline constexpr double kPressingLateral[] = {0.5, 1.0};
inline constexpr double kPressingDown[] = {0.0, -0.05, -0.1, -0.2, -0.3, -0.5, -1.0};
void ProbePressing(GoalEnv& env, const ProbeSettings& settings, Recorder& out);

// §1, §5 push_probe.cc (FetchPush): centred pushes at a_z = 0, −0.1, −0.5 (block travel, ±25 %);
// an off-centre push (yaw and travel, ±30 %); the block's slide after the gripper stops (±30 %);
// high pushes with the fingertips 15 and 7 mm below the block's top (travel ±25 %, gripper rise);
// slow approaches from the side (grip–block distance at the first move, ±3 mm) and from above
// (grip site height over the block's centre, ±3 mm; the block pushed into the table, ±30 %).
inline constexpr double kPushDown[] = {0.0, -0.1, -0.5};
void ProbePushes(GoalEnv& env, const ProbeSettings& settings, Recorder& out);

// §2 velocity_probe.cc (FetchReach, FetchPickAndPlace): a = +x held; grip velp·dt from the
// observation against the step's displacement, first step and steady state; ratio ±10 %.
void ProbeHeldVelocity(GoalEnv& env, const ProbeSettings& settings, Recorder& out);

// §2, §3, §4, §5 random_policy_probe.cc (all tasks): uniform and gauss random policies;
// per-component observation std, velocity ratio, random-policy fractions, displacement
// quantiles and (FetchPickAndPlace) blow-ups.
struct RandomPolicyRows {
  bool near_edge = false;  // fraction of episodes ending at x < 1.05, the small table's near edge
  bool blowups = false;    // blow-up rows, over max(episodes, blowup_episodes) episodes per policy
};
void ProbeRandomPolicies(GoalEnv& env, const ProbeSettings& settings, const RandomPolicyRows& rows, Recorder& out);

// §4 workspace_probe.cc (all tasks): end points of ±x, ±y, ±z and zero actions held 50 steps.
void ProbeWorkspace(GoalEnv& env, const ProbeSettings& settings, Recorder& out);

// §5 slide_strike_probe.cc (FetchSlide): a_x ∈ {0.25, 0.5, 0.75, 1} for 1 and 3 steps; puck travel.
inline constexpr double kStrikeSpeeds[] = {0.25, 0.5, 0.75, 1.0};
inline constexpr int kStrikeSteps[] = {1, 3};
void ProbeSlideStrikes(GoalEnv& env, const ProbeSettings& settings, Recorder& out);

// §5 finger_probe.cc (FetchPickAndPlace): finger opening change per step, opening and closing.
void ProbeFingers(GoalEnv& env, const ProbeSettings& settings, Recorder& out);

}  // namespace optionher::parity
