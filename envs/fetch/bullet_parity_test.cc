// The Bullet Fetch physics against the reference's (MuJoCo) numbers of the parity statistics:
// pressing on the table, velocity observations, PickAndPlace stability, workspace, objects.
#include <cstdio>

#include <gtest/gtest.h>

#include "envs/fetch/parity_probe.h"
#include "envs/fetch_pick_and_place/fetch_pick_and_place.h"

namespace optionher::fetch::probe {
namespace {

TEST(BulletParityReport, Fingers) {
  ProbeWorld w(FetchPickAndPlaceTask(), {1.2, 0.6});
  for (double c : {1.0, 1.0, 1.0, -1.0, -1.0, -1.0, -1.0}) {
    w.Act({0, 0, 0, c});
    const auto q = w.world().FingerPositions();
    const auto v = w.world().FingerVelocities();
    const Vec3 g = w.grip();
    std::printf("cmd %.0f q %.4f %.4f v %.3f %.3f grip %.4f %.4f %.4f\n", c, q[0], q[1], v[0], v[1], g[0], g[1], g[2]);
  }
}

TEST(BulletParityReport, Prints) {
  std::printf("press a_y=1:");
  for (double az : {0.0, -0.05, -0.1, -0.2, -0.3, -0.5, -1.0}) std::printf(" %.1f", PressLateralSpeed(1, az));
  std::printf("\npress a_y=.5: %.1f %.1f\n", PressLateralSpeed(0.5, -0.1), PressLateralSpeed(0.5, -1));
  std::printf("push:");
  for (double az : {0.0, -0.1, -0.5}) std::printf(" %.1f", CentredPushTravel(az));
  std::printf("\nheld vel:");
  for (const auto& r : HeldVelocityRatio(6)) std::printf(" (%.4f %.4f %.2f)", r[0], r[1], r[0] / r[1]);
  std::printf("\n");
  for (const char* env : {"FetchReach", "FetchPush", "FetchSlide", "FetchPickAndPlace"}) {
    for (Policy p : {Policy::kUniform, Policy::kGauss}) {
      const auto s = RunRandomPolicy(env, p, 200, 1);
      std::printf("%s %s: velratio %.3f (%.4f/%.4f) blowups %d (%d %d %d) moved %.3f near %.3f off %.3f succ %.3f p90 %.4f\n  std:",
                  env, p == Policy::kUniform ? "uni" : "gau", s.mean_abs_grip_vel_obs / s.mean_abs_grip_disp,
                  s.mean_abs_grip_vel_obs, s.mean_abs_grip_disp, s.blowups, s.blowup_reasons[0], s.blowup_reasons[1], s.blowup_reasons[2], s.moved_fraction, s.near_fraction,
                  s.off_table_fraction, s.success_fraction, s.displacement_p90);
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
    std::printf("%s: t20 (%.3f %.3f %.4f) t50 (%.3f %.3f %.4f)\n", name, e20[0], e20[1], e20[2], e50[0], e50[1], e50[2]);
  }
  std::printf("fingers open:");
  for (double q : FingerSequence(1, 3)) std::printf(" %.4f", q);
  std::printf(" close:");
  for (double q : FingerSequence(-1, 3)) std::printf(" %.4f", q);
  std::printf("\n");
}

}  // namespace
}  // namespace optionher::fetch::probe
