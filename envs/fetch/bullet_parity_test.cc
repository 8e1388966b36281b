// The Bullet Fetch physics against the reference's (MuJoCo 2.2.2, Gymnasium-Robotics v4) numbers
// of the parity statistics (pressing on the table, pushes, velocity observations, PickAndPlace
// stability, fingers, sag), with the tolerances the two engines must keep. Reference values:
// the independent probe that stepped both simulators with the same actions.
//
// The full table of these statistics (slow, not part of the default suite):
//   build/envs/fetch/bullet_parity_test --gtest_also_run_disabled_tests --gtest_filter='*Report*'
#include <algorithm>
#include <cmath>
#include <memory>
#include <utility>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <BulletCollision/CollisionShapes/btBoxShape.h>

#include "envs/fetch/bullet_scene.h"
#include "envs/fetch/bullet_vec.h"
#include "envs/fetch/fetch_geometry.h"
#include "envs/fetch/free_joint_damping.h"
#include "envs/fetch/friction_rules.h"
#include "envs/fetch/parity_probe.h"
#include "envs/fetch_push/fetch_push.h"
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

// Pushed with the fingertips 7 mm below its top edge, the block tips. The reference's weld, solved
// together with the contacts, holds the gripper against the tipping block's push (it rises 5 mm)
// and the block travels 193 mm in 8 steps (`optionher parity --env FetchPush --only pushes`). The
// default drive lets the block lift the gripper over it; cancelling the object's contact force
// (weld_object_rejection) keeps the gripper down and the block going.
TEST(BulletParity, AWeldThatHoldsAgainstTheObjectKeepsPushingNearTheBlocksTop) {
  const HighPushResult loose = HighPush(0.007);
  const HighPushResult held = HighPush(0.007, {{"weld_object_rejection", 0.95}});
  EXPECT_LT(loose.travel_mm, 100.0);
  EXPECT_GT(loose.rise_mm, 10.0);
  EXPECT_GT(held.travel_mm, 1.8 * loose.travel_mm);
  EXPECT_LT(held.rise_mm, 0.7 * loose.rise_mm);
  // Lower down the default gripper is lifted less and pushes as far as the held one.
  const HighPushResult low = HighPush(0.015);
  const HighPushResult low_held = HighPush(0.015, {{"weld_object_rejection", 0.95}});
  ExpectWithin(low_held.travel_mm, low.travel_mm, 0.1, "fingertips 15 mm below the top");
  EXPECT_LT(low_held.rise_mm, 1.0);
}

// The numbers behind docs/ENVS.md's "The drive against the object".
TEST(BulletParity, DISABLED_ReportHighPush) {
  for (double rejection : {0.0, 0.5, 0.9, 0.95}) {
    for (double depth : {0.015, 0.007}) {
      const HighPushResult push = HighPush(depth, {{"weld_object_rejection", rejection}});
      std::printf("bullet weld_object_rejection %.2f, fingertips %.0f mm below the top: travel %.1f mm, rise %.1f mm\n",
                  rejection, 1000 * depth, push.travel_mm, push.rise_mm);
    }
  }
}

// The object–table friction of a bare block's test: rolling friction (m) and the cone's shape;
// and the damping of the block's free joint (N·m·s/rad; the reference model's is 0.01).
struct BlockFriction {
  double rolling = 0.0;
  bool pyramidal = false;
  double joint_damping = 0.0;
};

// A bare block on the Push table, given `speed` (m/s) towards the robot and `degrees` to its left,
// as the default scene steps it: its travel until it stops (mm) and how far its centre rose
// meanwhile (mm; it rises when the block pitches onto its leading edge).
struct BareSlide {
  double travel_mm = 0.0;
  double rise_mm = 0.0;
};
BareSlide SlideBareBlock(double speed, double degrees, BlockFriction friction) {
  const FetchTask task = FetchPushTask();
  BulletScene scene(20);
  btCollisionShape* table = scene.AddShape(std::make_unique<btBoxShape>(ToBt(task.table.half_extents)));
  scene.AddRigidBody(table, 0, btTransform(btQuaternion::getIdentity(), ToBt(task.table.centre)),
                     {task.table.friction, task.table.spinning_friction});
  const double half = geometry::kBlockHalfSize;
  btCollisionShape* box = scene.AddShape(std::make_unique<btBoxShape>(btVector3(half, half, half)));
  btRigidBody* block = scene.AddRigidBody(
      box, geometry::kObjectMass,
      btTransform(btQuaternion::getIdentity(), btVector3(1.25, 0.75, static_cast<btScalar>(task.object_rest_z))),
      {task.object_friction, geometry::kObjectSpinningFriction, friction.rolling});
  if (friction.pyramidal) UsePyramidalFriction(scene.world(), block);
  const double dt = geometry::kControlPeriod / 10;
  for (int i = 0; i < 50; ++i) scene.Step(dt);  // settle
  const btVector3 start = block->getWorldTransform().getOrigin();
  const double angle = degrees * M_PI / 180.0;
  block->setLinearVelocity(
      btVector3(static_cast<btScalar>(-speed * std::cos(angle)), static_cast<btScalar>(speed * std::sin(angle)), 0));
  BareSlide out;
  for (int i = 0; i < 250; ++i) {
    if (friction.joint_damping > 0) DampFreeJoint(*block, friction.joint_damping, dt);
    scene.Step(dt);
    out.rise_mm = std::max(out.rise_mm, 1000.0 * (block->getWorldTransform().getOrigin().z() - start.z()));
  }
  const btVector3 end = block->getWorldTransform().getOrigin();
  out.travel_mm = 1000.0 * std::hypot(end.x() - start.x(), end.y() - start.y());
  return out;
}

// A μ = 1 cube is at its tipping threshold (μ = half-width / centre height): slowing down on
// Bullet's rigid contacts it pitches onto its leading edge and rocks back. The MuJoCo engine's
// bare block stays flat (envs/fetch/mujoco_world_test.cc).
TEST(BulletParity, RollingFrictionKeepsASlowingBlockFlat) {
  for (double speed : {0.4, 0.75, 1.0}) {
    EXPECT_LT(SlideBareBlock(speed, 0.0, {0.003, false}).rise_mm, 1.0) << "speed " << speed;
  }
  EXPECT_GT(SlideBareBlock(0.75, 0.0, {}).rise_mm, 2.0) << "without rolling friction the block pitches onto its edge";
}

// MuJoCo's pyramidal cone: the MuJoCo engine's bare block slides 11.7 / 40.1 / 71.3 mm from 0.4 /
// 0.75 / 1.0 m/s along a diagonal of the table (its ReportBareBlockSlide), 1.25–1.6 times as far
// as along the x axis. Bullet's isotropic friction slides it as far in every direction.
TEST(BulletParity, ThePyramidalConeLetsABlockSlideFurtherAlongTheDiagonalsAsTheReferences) {
  const BlockFriction mujoco_like{0.003, true};
  for (const auto& [speed, travel] : std::vector<std::array<double, 2>>{{0.4, 11.7}, {0.75, 40.1}, {1.0, 71.3}}) {
    const double diagonal = SlideBareBlock(speed, 45.0, mujoco_like).travel_mm;
    ExpectWithin(diagonal, travel, 0.15, "pyramidal, diagonal, speed " + std::to_string(speed));
    EXPECT_GT(diagonal, 1.25 * SlideBareBlock(speed, 0.0, mujoco_like).travel_mm) << "speed " << speed;
  }
  const BlockFriction isotropic{0.003, false};
  ExpectWithin(SlideBareBlock(1.0, 45.0, isotropic).travel_mm, SlideBareBlock(1.0, 0.0, isotropic).travel_mm, 0.1,
               "isotropic: the same in every direction");
}

// The numbers behind docs/ENVS.md's "Object–table friction".
TEST(BulletParity, DISABLED_ReportBareBlockSlide) {
  for (const auto& [name, friction] : std::vector<std::pair<const char*, BlockFriction>>{
           {"isotropic, no rolling friction", {}},
           {"isotropic, rolling friction 0.003 m", {0.003, false}},
           {"pyramidal, rolling friction 0.003 m", {0.003, true}},
           {"isotropic, joint damping 0.01", {0.0, false, geometry::kObjectJointDamping}},
           {"pyramidal, joint damping 0.01", {0.0, true, geometry::kObjectJointDamping}}}) {
    for (double degrees : {0.0, 15.0, 30.0, 45.0}) {
      std::printf("bullet %s, %.0f degrees off the x axis:", name, degrees);
      for (double speed : {0.4, 0.75, 1.0}) {
        const BareSlide slide = SlideBareBlock(speed, degrees, friction);
        std::printf(" %.2f m/s: travel %.1f mm, rise %.1f mm;", speed, slide.travel_mm, slide.rise_mm);
      }
      std::printf("\n");
    }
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
