// The probes on a kinematic stand-in whose statistics are known in closed form.
#include "envs/parity/probes.h"

#include <cmath>

#include <gtest/gtest.h>

#include "envs/parity/parity_suite.h"
#include "envs/parity/testing/kinematic_fetch.h"

namespace optionher::parity {
namespace {

using testing::KinematicFetch;
using testing::KinematicFetchOptions;

const Measurement& Get(const std::vector<Measurement>& ms, const std::string& id) {
  for (const auto& m : ms) {
    if (m.id == id) return m;
  }
  ADD_FAILURE() << "no row " << id;
  static const Measurement none{};
  return none;
}

ProbeSettings Small() {
  ProbeSettings s;
  s.episodes = 20;
  s.blowup_episodes = 30;
  return s;
}

TEST(PressingProbe, MeasuresTheLateralSpeedOverSteps3To10AndThePressDepth) {
  KinematicFetch env({});
  Recorder out;
  ProbePressing(env, Small(), out);
  ASSERT_EQ(out.measurements().size(), 21u);
  // The stand-in's floor is its start height, 0.42: 20 mm above the table top however hard it presses.
  EXPECT_NEAR(Get(out.measurements(), "pressing/height/az=-1").value[0], 20.0, 1e-9);
  EXPECT_NEAR(Get(out.measurements(), "pressing/height/az=0").value[0], 20.0, 1e-9);
  // 0.6 × 0.05 m × a_y per step, whatever a_z (the floor is the start height).
  EXPECT_NEAR(Get(out.measurements(), "pressing/ay=1/az=-0.05").value[0], 30.0, 1e-9);
  EXPECT_NEAR(Get(out.measurements(), "pressing/ay=0.5/az=-1").value[0], 15.0, 1e-9);
  EXPECT_EQ(Get(out.measurements(), "pressing/ay=1/az=0").unit, "mm/step");
}

TEST(VelocityProbe, RatioIsTheObservedOverTheActualDisplacement) {
  KinematicFetchOptions o;
  o.name = "FetchReach";
  o.start = {1.34, 0.75, 0.53};
  o.velocity_factor = 0.73;
  KinematicFetch env(o);
  Recorder out;
  ProbeHeldVelocity(env, Small(), out);
  EXPECT_NEAR(Get(out.measurements(), "velocity/held_x/steady/ratio").value[0], 0.73, 1e-12);
  EXPECT_NEAR(Get(out.measurements(), "velocity/held_x/first/ratio").value[0], 0.73, 1e-12);
  EXPECT_NEAR(Get(out.measurements(), "velocity/held_x/first/displacement").value[0], 0.03, 1e-12);
}

TEST(WorkspaceProbe, RecordsTheEndPointsOfConstantActions) {
  KinematicFetch env({});
  Recorder out;
  ProbeWorkspace(env, Small(), out);
  ASSERT_EQ(out.measurements().size(), 14u);  // 7 actions × (t = 20, t = 50)
  const auto& plus_x = Get(out.measurements(), "workspace/+x/t=20").value;
  EXPECT_NEAR(plus_x[0], 1.55, 1e-12);  // 1.35 + 20 × 0.03, clamped at the box
  EXPECT_NEAR(Get(out.measurements(), "workspace/-y/t=20").value[1], 0.4, 1e-12);  // 0.75 − 0.6, clamped
  EXPECT_NEAR(Get(out.measurements(), "workspace/+z/t=20").value[2], 1.0, 1e-12);
  EXPECT_NEAR(Get(out.measurements(), "workspace/0/t=50").value[2], 0.42, 1e-12);
}

TEST(RandomPolicyProbe, ReadsFractionsStdsAndVelocityRatioFromObservations) {
  KinematicFetchOptions o;
  o.velocity_factor = 0.86;
  KinematicFetch env(o);
  Recorder out;
  RandomPolicyRows rows;
  rows.near_edge = true;
  rows.blowups = true;
  ProbeRandomPolicies(env, Small(), rows, out);
  const auto& ms = out.measurements();
  EXPECT_NEAR(Get(ms, "random/uniform/velocity/ratio").value[0], 0.86, 1e-9);
  EXPECT_NEAR(Get(ms, "random/gauss/velocity/ratio").value[0], 0.86, 1e-9);
  EXPECT_EQ(Get(ms, "random/uniform/moved").value[0], 0.0);             // the stand-in's object never moves
  EXPECT_EQ(Get(ms, "random/uniform/displacement/p90").value[0], 0.0);
  // Some episodes pass within 5 cm of the object, which still does not move.
  EXPECT_EQ(Get(ms, "random/uniform/displacement/touched_mean").value[0], 0.0);
  EXPECT_EQ(Get(ms, "random/gauss/displacement/touched_median").value[0], 0.0);
  EXPECT_EQ(Get(ms, "random/uniform/std/object_pos.x").value[0], 0.0);
  EXPECT_EQ(Get(ms, "random/gauss/std/fingers.r").value[0], 0.0);        // blocked
  EXPECT_GT(Get(ms, "random/uniform/std/grip_pos.x").value[0], 0.01);
  EXPECT_GT(Get(ms, "random/uniform/std/grip_pos.x").standard_error, 0.0);
  EXPECT_EQ(Get(ms, "random/uniform/blowup/any").value[0], 0.0);
  // Blow-up rows use max(episodes, blowup_episodes) episodes per policy.
  EXPECT_NE(Get(ms, "random/uniform/blowup/any").group.find("30 episodes"), std::string::npos);
  // 25 std rows per policy.
  int stds = 0;
  for (const auto& m : ms) stds += m.id.find("/std/") != std::string::npos;
  EXPECT_EQ(stds, 50);
}

TEST(RandomPolicyProbe, WithNoEpisodeNearTheObjectItsTouchRowsExistWithoutAValue) {
  KinematicFetchOptions o;
  o.travel = 0.05;  // 2.5 mm per full step: never within 5 cm of the object, 16 cm away
  KinematicFetch far(o);
  Recorder out;
  ProbeRandomPolicies(far, Small(), {}, out);
  EXPECT_EQ(Get(out.measurements(), "random/uniform/within_5cm").value[0], 0.0);
  EXPECT_TRUE(std::isnan(Get(out.measurements(), "random/uniform/displacement/touched_mean").value[0]));
  // Not judged when neither engine has it; a failure when only one has.
  KinematicFetch near({});
  Recorder near_out;
  ProbeRandomPolicies(near, Small(), {}, near_out);
  const auto same = PairRows(out.measurements(), out.measurements());
  const auto different = PairRows(near_out.measurements(), out.measurements());
  for (const char* id : {"random/uniform/displacement/touched_mean", "random/gauss/displacement/touched_median"}) {
    for (const auto& row : same) {
      if (row.id == id) {
        EXPECT_EQ(row.Status(), RowStatus::kInfo) << id;
      }
    }
    for (const auto& row : different) {
      if (row.id == id) {
        EXPECT_EQ(row.Status(), RowStatus::kFail) << id;
      }
    }
  }
}

TEST(RandomPolicyProbe, BlowUpsAreCountedPerCause) {
  KinematicFetchOptions o;
  o.box_min = {1.0, 0.4, 0.30};  // lets the stand-in sink below z 0.38
  o.travel = 3.0;                // 15 cm per full step: every episode jumps
  KinematicFetch env(o);
  Recorder out;
  RandomPolicyRows rows;
  rows.blowups = true;
  ProbeRandomPolicies(env, Small(), rows, out);
  EXPECT_EQ(Get(out.measurements(), "random/uniform/blowup/jump").value[0], 1.0);
  EXPECT_GT(Get(out.measurements(), "random/uniform/blowup/below_z").value[0], 0.0);
  EXPECT_EQ(Get(out.measurements(), "random/uniform/blowup/finger").value[0], 0.0);
}

TEST(FingerProbe, MeasuresTheChangePerStep) {
  KinematicFetchOptions o;
  o.name = "FetchPickAndPlace";
  o.block_gripper = false;
  KinematicFetch env(o);
  Recorder out;
  ProbeFingers(env, Small(), out);
  EXPECT_NEAR(Get(out.measurements(), "fingers/open/step=1").value[0], 20.0, 1e-9);
  EXPECT_NEAR(Get(out.measurements(), "fingers/open/step=3").value[0], 10.0, 1e-9);  // stops at 0.05
  EXPECT_NEAR(Get(out.measurements(), "fingers/close/step=1").value[0], -20.0, 1e-9);
}

TEST(ParitySuite, SameEnginesPassEveryRowAndDifferentOnesFailTheRightRows) {
  KinematicFetch a({}), b({});
  KinematicFetchOptions slow;
  slow.travel = 0.3;
  KinematicFetch c(slow);
  const auto reference = Measure(a, Small());
  const auto same = PairRows(reference, Measure(b, Small()));
  for (const auto& row : same) EXPECT_NE(row.Status(), RowStatus::kFail) << row.id;
  const auto different = PairRows(reference, Measure(c, Small()));
  for (const auto& row : different) {
    if (row.id.rfind("pressing/ay=", 0) == 0) {
      EXPECT_EQ(row.Status(), RowStatus::kFail) << row.id;  // half the speed
    }
    if (row.id.find("goal_mean_xy") != std::string::npos) {
      EXPECT_EQ(row.Status(), RowStatus::kPass);  // the same goals
    }
  }
}

TEST(ParitySuite, FamiliesFollowTheTasks) {
  const auto names = [](const std::string& env) {
    std::vector<std::string> out;
    for (const auto* f : FamiliesFor(env)) out.push_back(f->name);
    return out;
  };
  EXPECT_EQ(names("FetchPush"), (std::vector<std::string>{"pressing", "pushes", "workspace", "random"}));
  EXPECT_EQ(names("FetchSlide"), (std::vector<std::string>{"strikes", "workspace", "random"}));
  EXPECT_EQ(names("FetchPickAndPlace"), (std::vector<std::string>{"fingers", "velocity", "workspace", "random"}));
  EXPECT_EQ(names("FetchReach"), (std::vector<std::string>{"velocity", "workspace", "random"}));
  EXPECT_TRUE(names("BitFlipping").empty());
}

}  // namespace
}  // namespace optionher::parity
