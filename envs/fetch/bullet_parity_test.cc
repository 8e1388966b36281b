// The Bullet Fetch physics against the reference's (MuJoCo 2.2.2, Gymnasium-Robotics v4) numbers
// of the parity statistics (pressing on the table, pushes, velocity observations, PickAndPlace
// stability, fingers, sag), with the tolerances the two engines must keep. Reference values:
// the independent probe that stepped both simulators with the same actions.
//
// The full table of these statistics (slow, not part of the default suite):
//   build/envs/fetch/bullet_parity_test --gtest_also_run_disabled_tests --gtest_filter='*Report*'
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "envs/fetch/parity_probe.h"
#include "envs/fetch_reach/fetch_reach.h"

namespace optionher::fetch::probe {
namespace {

void ExpectWithin(double value, double reference, double relative, const std::string& what) {
  EXPECT_NEAR(value, reference, relative * std::fabs(reference)) << what;
}

TEST(BulletParity, PressingOnTheTableSlowsTheGripperButNeverFreezesIt) {
  // (a_y, a_z) → mean lateral speed in mm per step, reference values; tolerance ±25 %.
  const std::vector<std::array<double, 3>> cells = {{1, 0, 33.1},     {1, -0.05, 31.4}, {1, -0.1, 29.7},
                                                    {1, -0.2, 26.5},  {1, -0.3, 23.6},  {1, -0.5, 19.9},
                                                    {1, -1, 18.1},    {0.5, -0.1, 13.2}, {0.5, -1, 8.0}};
  for (const auto& [a_y, a_z, reference] : cells) {
    ExpectWithin(PressLateralSpeed(a_y, a_z), reference, 0.25, "a_y " + std::to_string(a_y) + " a_z " +
                                                                   std::to_string(a_z));
  }
}

TEST(BulletParity, CentredPushesWhilePressingMoveTheBlock) {
  // Block travel in mm of a = (1, 0, a_z) held 8 steps; tolerance ±25 %.
  for (const auto& [a_z, reference] : std::vector<std::array<double, 2>>{{0, 244.5}, {-0.1, 229}, {-0.5, 118}}) {
    ExpectWithin(CentredPushTravel(a_z), reference, 0.25, "a_z " + std::to_string(a_z));
  }
}

TEST(BulletParity, VelocityObservationIsTheDeceleratingEndOfStepVelocity) {
  const auto steps = HeldVelocityRatio(6);
  for (int t = 1; t < 5; ++t) {
    // Tracking stays the reference's 0.028–0.033 m per full-action step...
    EXPECT_GT(steps[t][1], 0.028) << t;
    EXPECT_LT(steps[t][1], 0.033) << t;
    // ...while the observed velocity × dt is 0.73 of it (±10 %), not the step's mean velocity.
    ExpectWithin(steps[t][0] / steps[t][1], 0.73, 0.10, "step " + std::to_string(t));
  }
  // Reach under uniform actions: observed grip velocity std per axis 0.0147–0.0149 (±25 %).
  const RandomPolicyStats s = RunRandomPolicy("FetchReach", Policy::kUniform, 40, 3);
  for (int axis = 5; axis < 8; ++axis) ExpectWithin(s.obs_std[axis], 0.0148, 0.25, "axis " + std::to_string(axis));
}

TEST(BulletParity, PickAndPlaceNeverBlowsUpUnderRandomActions) {
  for (Policy policy : {Policy::kUniform, Policy::kGauss}) {
    const RandomPolicyStats s = RunRandomPolicy("FetchPickAndPlace", policy, 150, 7);
    // A jump of more than 0.1 m in one step or a finger outside its range: no drive does that.
    EXPECT_EQ(s.blowup_reasons[1], 0);
    EXPECT_EQ(s.blowup_reasons[2], 0);
    for (double std : s.obs_std) EXPECT_LT(std, 0.5);  // was up to 1.6 before the weld drive
  }
}

TEST(BulletParity, FingersOpenAsFastAsTheReference) {
  const auto open = FingerSequence(1, 2);
  ExpectWithin(open[0], 0.0407, 0.25, "after 1 step");
  ExpectWithin(open[1], 0.05, 0.25, "after 2 steps");
}

TEST(BulletParity, AnIdleGripperSagsUnderItsWeight) {
  // The weld carries 95 % of the weight: the reference sinks 0.18 mm per step at a = 0.
  const double start = ConstantActionEnd("FetchReach", {0, 0, 0, 0}, 0)[2];
  const double sag_per_step = (start - ConstantActionEnd("FetchReach", {0, 0, 0, 0}, 50)[2]) / 50;
  EXPECT_GT(sag_per_step, 0.00005);
  EXPECT_LT(sag_per_step, 0.0003);
}

TEST(BulletParity, DISABLED_Report) {
  std::printf("press a_y=1:");
  for (double az : {0.0, -0.05, -0.1, -0.2, -0.3, -0.5, -1.0}) std::printf(" %.1f", PressLateralSpeed(1, az));
  std::printf("\npress a_y=0.5: a_z=-0.1 %.1f, a_z=-1 %.1f\n", PressLateralSpeed(0.5, -0.1), PressLateralSpeed(0.5, -1));
  std::printf("centred push a_z = 0, -0.1, -0.5:");
  for (double az : {0.0, -0.1, -0.5}) std::printf(" %.1f", CentredPushTravel(az));
  std::printf("\nReach +x held (obs vel·dt, displacement, ratio):");
  for (const auto& r : HeldVelocityRatio(6)) std::printf(" (%.4f %.4f %.2f)", r[0], r[1], r[0] / r[1]);
  std::printf("\n");
  for (const char* env : {"FetchReach", "FetchPush", "FetchSlide", "FetchPickAndPlace"}) {
    for (Policy p : {Policy::kUniform, Policy::kGauss}) {
      const auto s = RunRandomPolicy(env, p, 1000, 1);
      std::printf("%s %s: mean|vel·dt| / mean|disp| %.3f (%.4f / %.4f); blow-ups %d (low %d, jump %d, fingers %d); "
                  "moved %.3f near %.3f off-table %.3f success %.3f p90 %.4f\n  obs std:",
                  env, p == Policy::kUniform ? "uniform" : "gauss", s.mean_abs_grip_vel_obs / s.mean_abs_grip_disp,
                  s.mean_abs_grip_vel_obs, s.mean_abs_grip_disp, s.blowups, s.blowup_reasons[0],
                  s.blowup_reasons[1], s.blowup_reasons[2], s.moved_fraction, s.near_fraction, s.off_table_fraction,
                  s.success_fraction, s.displacement_p90);
      for (double x : s.obs_std) std::printf(" %.4f", x);
      std::printf("\n");
    }
  }
  for (const auto& [name, a] : std::vector<std::pair<const char*, std::array<double, 4>>>{
           {"Reach +x", {1, 0, 0, 0}}, {"Reach -x", {-1, 0, 0, 0}}, {"Push -x", {-1, 0, 0, 0}},
           {"Reach +y", {0, 1, 0, 0}}, {"Reach -y", {0, -1, 0, 0}}, {"Reach +z", {0, 0, 1, 0}},
           {"Reach 0", {0, 0, 0, 0}}, {"Reach -z", {0, 0, -1, 0}}}) {
    const std::string env = std::string(name).rfind("Push", 0) == 0 ? "FetchPush" : "FetchReach";
    const Vec3 e20 = ConstantActionEnd(env, a, 20), e50 = ConstantActionEnd(env, a, 50);
    std::printf("%s: t=20 (%.3f %.3f %.4f) t=50 (%.3f %.3f %.4f)\n", name, e20[0], e20[1], e20[2], e50[0], e50[1],
                e50[2]);
  }
  {
    ProbeWorld w(FetchReachTask(), {0, 0});
    std::printf("Reach a = (1,0,0) x 5, grip dx per step:");
    for (int t = 0; t < 5; ++t) {
      const double x0 = w.grip()[0];
      w.Act({1, 0, 0, 0});
      std::printf(" %.4f", w.grip()[0] - x0);
    }
    const double released = w.grip()[0];
    for (int t = 0; t < 5; ++t) w.Act({0, 0, 0, 0});
    std::printf("; coast after release %.4f\n", w.grip()[0] - released);
  }
  std::printf("fingers open:");
  for (double q : FingerSequence(1, 3)) std::printf(" %.4f", q);
  std::printf("; close:");
  for (double q : FingerSequence(-1, 3)) std::printf(" %.4f", q);
  std::printf("\n");
}

// PARITY §3 at its full count: 5000 uniform + 5000 gauss episodes (about a minute).
TEST(BulletParity, DISABLED_ReportPickAndPlaceBlowUps) {
  for (Policy p : {Policy::kUniform, Policy::kGauss}) {
    const auto s = RunRandomPolicy("FetchPickAndPlace", p, 5000, 11);
    std::printf("FetchPickAndPlace %s, 5000 episodes: blow-ups %d (grip below z 0.38 %d, jump > 0.1 m %d, "
                "finger out of range %d)\n",
                p == Policy::kUniform ? "uniform" : "gauss", s.blowups, s.blowup_reasons[0], s.blowup_reasons[1],
                s.blowup_reasons[2]);
  }
}

}  // namespace
}  // namespace optionher::fetch::probe
