// The MuJoCo engine against the reference numbers measured with Gymnasium-Robotics v4 logic on
// libmujoco 2.2.2 (start states, free-space tracking, fingers, pressing on the table), and its
// settings and model-directory errors.
#include "envs/fetch/mujoco_world.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <unistd.h>

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include "core/errors.h"
#include "core/params.h"
#include "envs/fetch/fetch_geometry.h"
#include "envs/fetch/fetch_test_support.h"
#include "envs/fetch/mujoco_model.h"
#include "envs/fetch/mujoco_test_support.h"
#include "envs/fetch_push/fetch_push.h"

namespace optionher::fetch {
namespace {

using testing::Hold;
using testing::MakeFetch;
using testing::MujocoParams;

struct StartState {
  const char* env;
  Vec3 grip;
  double object_z;  // height_offset; < 0 without an object
};

TEST(MujocoWorld, StartsWhereTheReferenceSetUpLeavesTheGripper) {
  OPTIONHER_REQUIRE_MUJOCO_ASSETS();
  for (const StartState& want : {StartState{"FetchReach", {1.34186, 0.74910, 0.53471}, -1.0},
                                 StartState{"FetchPush", {1.34821, 0.74895, 0.41362}, 0.42470},
                                 StartState{"FetchSlide", {0.99612, 0.74891, 0.41267}, 0.41402},
                                 StartState{"FetchPickAndPlace", {1.34196, 0.74910, 0.53471}, 0.42470}}) {
    const auto env = MakeFetch(want.env, MujocoParams());
    for (uint64_t seed : {0, 1}) {
      // Push and Slide start pressed onto the table; their grip x lands 0.05–0.06 mm short of
      // the reference's (Reach and PickAndPlace agree to 0.01 mm).
      const ObsView start(env->Reset(seed));
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(start.grip[k], want.grip[k], 1e-4) << want.env << " axis " << k;
      if (want.object_z > 0) {
        EXPECT_NEAR(start.object[2], want.object_z, 1e-5) << want.env;
      }
      // The set-up settles with free fingers (the reference forces them shut only after a step).
      EXPECT_LT(std::fabs(start.fingers[0]) + std::fabs(start.fingers[1]), 2e-3) << want.env;
    }
  }
}

TEST(MujocoWorld, TracksAFullActionAsTheReference) {
  OPTIONHER_REQUIRE_MUJOCO_ASSETS();
  const auto env = MakeFetch("FetchReach", MujocoParams());
  Vec3 last = ObsView(env->Reset(0)).grip;
  const double expected[] = {0.0295, 0.0321, 0.0314, 0.0306, 0.0286};
  for (double dx : expected) {
    const ObsView now(env->Step({1, 0, 0, 0}).obs);
    EXPECT_NEAR(now.grip[0] - last[0], dx, 0.02 * dx);
    EXPECT_LT(std::fabs(now.grip[1] - last[1]), 1e-3);  // lateral cross-talk
    last = now.grip;
  }
}

TEST(MujocoWorld, VelocityObservationIsTheEndOfStepVelocity) {
  OPTIONHER_REQUIRE_MUJOCO_ASSETS();
  // PARITY.md §2: the site velocity × dt is below the step's displacement (0.0258 for 0.0295 on
  // the first step of a held +x), because the weld is decelerating the arm at the end of a step.
  const auto env = MakeFetch("FetchReach", MujocoParams());
  const Vec3 start = ObsView(env->Reset(0)).grip;
  const GoalObs first = env->Step({1, 0, 0, 0}).obs;
  EXPECT_NEAR(first.observation[5], 0.0258, 0.03 * 0.0258);  // grip_velp · dt, x
  EXPECT_NEAR(ObsView(first).grip[0] - start[0], 0.0295, 0.03 * 0.0295);
  // Steady state (third step): 0.0229 for 0.0314.
  const GoalObs second = env->Step({1, 0, 0, 0}).obs;
  const GoalObs third = env->Step({1, 0, 0, 0}).obs;
  EXPECT_NEAR(third.observation[5], 0.0229, 0.03 * 0.0229);
  EXPECT_NEAR(ObsView(third).grip[0] - ObsView(second).grip[0], 0.0314, 0.03 * 0.0314);
}

// Mean grip-site y travel per step over steps 3–10 of a held action from FetchPush's start, mm.
double PressingSpeed(double a_y, double a_z) {
  const auto env = MakeFetch("FetchPush", MujocoParams());
  env->Reset(0);
  const auto obs = Hold(*env, {0, a_y, a_z, 0}, 10);
  return (ObsView(obs[9]).grip[1] - ObsView(obs[1]).grip[1]) / 8 * 1000;
}

TEST(MujocoWorld, SlidesWhilePressingOnTheTableAsTheReference) {
  OPTIONHER_REQUIRE_MUJOCO_ASSETS();
  // PARITY.md §1, MuJoCo column.
  EXPECT_NEAR(PressingSpeed(1.0, 0.0), 33.1, 0.03 * 33.1);
  EXPECT_NEAR(PressingSpeed(1.0, -0.1), 29.7, 0.03 * 29.7);
  EXPECT_NEAR(PressingSpeed(1.0, -0.5), 19.9, 0.03 * 19.9);
  EXPECT_NEAR(PressingSpeed(1.0, -1.0), 18.1, 0.03 * 18.1);
  EXPECT_NEAR(PressingSpeed(0.5, -0.1), 13.2, 0.03 * 13.2);
  EXPECT_NEAR(PressingSpeed(0.5, -1.0), 8.0, 0.05 * 8.0);
}

// How far a gripper that comes down onto the block's centre and keeps pressing (15 steps at
// a_z = −0.3 from 10 cm above it, about 9 of them on the block) pushes the block into the table (mm).
double PressOnTheBlockSink(const nlohmann::json& params) {
  const auto env = MakeFetch("FetchPush", params);
  GoalObs obs = env->Reset(0);
  const Vec3 block = ObsView(obs).object;
  obs = testing::MoveGripperTo(*env, obs, {block[0], block[1], block[2] + 0.10}, 20);
  for (const GoalObs& o : Hold(*env, {0.0, 0.0, -0.3, 0.0}, 15)) obs = o;
  return 1000.0 * (block[2] - ObsView(obs).object[2]);
}

// The reference's soft object contacts give way under the weld's pull: the pressed block sinks
// 44 mm into the table (and pops back up when released). With a time constant at twice the
// timestep the object's contacts are stiff enough to hold it up.
TEST(MujocoWorld, APressOnTheBlockPushesItIntoTheTableUnlessItsContactsAreStiff) {
  OPTIONHER_REQUIRE_MUJOCO_ASSETS();
  EXPECT_NEAR(PressOnTheBlockSink(MujocoParams()), 44.0, 3.0);
  EXPECT_LT(PressOnTheBlockSink(MujocoParams({{"object_contact_timeconst", 0.004}})), 6.0);
}

// The MuJoCo engine's settings for a model built in a test: the shared model files.
FetchSettings TestModelSettings(double object_joint_damping = geometry::kObjectJointDamping) {
  FetchSettings settings;
  settings.engine = kMujocoEngine;
  settings.model_dir = testing::MujocoTestAssets();
  settings.object_joint_damping = object_joint_damping;
  return settings;
}

// The Push model's block, alone on the table (the gripper idle 9 cm away), given `speed` (m/s)
// towards the robot and `degrees` to its left (world frame): its travel until it stops (mm) and
// how far its centre rose meanwhile (mm; it would rise if the block pitched onto its edge).
std::array<double, 2> BareBlockSlide(double speed, double degrees) {
  const MujocoFetchModel model(FetchPushTask(), TestModelSettings());
  const mjModel* m = model.model();
  std::unique_ptr<mjData, void (*)(mjData*)> d(mj_makeData(m), mj_deleteData);
  model.ResetEpisode(d.get(), {1.25, 0.75});
  const int joint = mj_name2id(m, mjOBJ_JOINT, "object0:joint");
  double* pos = d->qpos + m->jnt_qposadr[joint];
  std::fill(pos + 3, pos + 7, 0.0);
  pos[3] = 1.0;  // upright and square to the table, whatever the set-up left
  for (int i = 0; i < 500; ++i) mj_step(m, d.get());  // settle
  const double x0 = pos[0], y0 = pos[1], z0 = pos[2];
  const double angle = degrees * M_PI / 180.0;
  d->qvel[m->jnt_dofadr[joint]] = -speed * std::cos(angle);
  d->qvel[m->jnt_dofadr[joint] + 1] = speed * std::sin(angle);
  double rise = 0.0;
  for (int i = 0; i < 500; ++i) {
    mj_step(m, d.get());
    rise = std::max(rise, pos[2] - z0);
  }
  return {1000.0 * std::hypot(pos[0] - x0, pos[1] - y0), 1000.0 * rise};
}

// The reference for Bullet's object–table rolling friction (envs/fetch/bullet_parity_test.cc):
// MuJoCo's soft contacts keep a slowing μ = 1 cube flat, and its pyramidal friction cone lets the
// block slide further the further its direction is from a table axis.
TEST(MujocoWorld, ABareBlockSlidesFlatAndFurthestAlongTheDiagonals) {
  OPTIONHER_REQUIRE_MUJOCO_ASSETS();
  for (double speed : {0.4, 0.75, 1.0}) {
    const auto [along_x, rise] = BareBlockSlide(speed, 0.0);
    EXPECT_LT(rise, 1.0) << "speed " << speed;
    EXPECT_GT(BareBlockSlide(speed, 45.0)[0], 1.15 * along_x) << "speed " << speed;
  }
}

// The Push model's block lifted 1.5 m above the table (clear of the arm) and spun at 10 rad/s
// about its z axis: its spin after one control period (20 steps of 2 ms).
double FreeSpinAfterOnePeriod(double object_joint_damping) {
  const MujocoFetchModel model(FetchPushTask(), TestModelSettings(object_joint_damping));
  const mjModel* m = model.model();
  std::unique_ptr<mjData, void (*)(mjData*)> d(mj_makeData(m), mj_deleteData);
  model.ResetEpisode(d.get(), {1.25, 0.75});
  const int joint = mj_name2id(m, mjOBJ_JOINT, "object0:joint");
  d->qpos[m->jnt_qposadr[joint] + 2] += 1.5;
  double* omega = d->qvel + m->jnt_dofadr[joint] + 3;  // body frame
  omega[2] = 10.0;
  for (int i = 0; i < 20; ++i) mj_step(m, d.get());
  return omega[2];
}

// The reference for Bullet's DampFreeJoint (free_joint_damping_test.cc): the model's damping 0.01
// leaves a 5 cm, 2 kg cube exp(−0.01 · 0.04 / 8.33e-4) = 0.62 of its spin after a control period;
// object_joint_damping replaces it.
TEST(MujocoWorld, TheObjectsFreeJointDampingSlowsItsSpinAndIsASetting) {
  OPTIONHER_REQUIRE_MUJOCO_ASSETS();
  const double inertia = geometry::kObjectMass * std::pow(2 * geometry::kBlockHalfSize, 2) / 6;
  EXPECT_NEAR(FreeSpinAfterOnePeriod(geometry::kObjectJointDamping),
              10 * std::exp(-geometry::kObjectJointDamping * 0.04 / inertia), 0.1);
  EXPECT_NEAR(FreeSpinAfterOnePeriod(0.0), 10.0, 1e-6);
  EXPECT_NEAR(FreeSpinAfterOnePeriod(0.02), 10 * std::exp(-0.02 * 0.04 / inertia), 0.1);
}

// The numbers behind docs/ENVS.md's "Object–table friction".
TEST(MujocoWorld, DISABLED_ReportBareBlockSlide) {
  OPTIONHER_REQUIRE_MUJOCO_ASSETS();
  for (double degrees : {0.0, 15.0, 30.0, 45.0}) {
    std::printf("mujoco, %.0f degrees off the x axis:", degrees);
    for (double speed : {0.4, 0.75, 1.0}) {
      const auto [travel, rise] = BareBlockSlide(speed, degrees);
      std::printf(" %.2f m/s: travel %.1f mm, rise %.1f mm;", speed, travel, rise);
    }
    std::printf("\n");
  }
}

struct HeldAction {
  const char* env;
  std::vector<double> action;
  int steps;
  Vec3 grip;  // the reference's grip site after `steps` steps
};

TEST(MujocoWorld, ReachesTheReferenceWorkspaceEnds) {
  OPTIONHER_REQUIRE_MUJOCO_ASSETS();
  // PARITY.md §4 and FETCH_ENVS.md §1.12, MuJoCo column: the arm folds, sags and swings.
  for (const HeldAction& held : {HeldAction{"FetchReach", {1, 0, 0, 0}, 50, {1.548, 0.745, 0.475}},
                                 HeldAction{"FetchReach", {-1, 0, 0, 0}, 20, {0.954, 0.748, 0.594}},
                                 HeldAction{"FetchReach", {-1, 0, 0, 0}, 50, {0.450, 0.486, 0.629}},
                                 HeldAction{"FetchReach", {0, 1, 0, 0}, 50, {0.992, 1.506, 0.477}},
                                 HeldAction{"FetchReach", {0, -1, 0, 0}, 50, {0.912, -0.057, 0.483}},
                                 HeldAction{"FetchReach", {0, 0, 1, 0}, 50, {1.196, 0.749, 1.046}},
                                 HeldAction{"FetchReach", {0, 0, 0, 0}, 50, {1.3430, 0.7491, 0.5256}},
                                 HeldAction{"FetchReach", {0, 0, -1, 0}, 50, {1.3404, 0.7491, 0.4153}},
                                 HeldAction{"FetchPush", {-1, 0, 0, 0}, 30, {0.993, 0.765, 0.309}},
                                 HeldAction{"FetchSlide", {1, 0, 0, 0}, 50, {1.193, 0.745, 0.461}}}) {
    const auto env = MakeFetch(held.env, MujocoParams());
    env->Reset(0);
    const ObsView end(Hold(*env, held.action, held.steps).back());
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(end.grip[k], held.grip[k], 0.005) << held.env << " a = (" << held.action[0] << ", "
                                                    << held.action[1] << ", " << held.action[2] << "), t = "
                                                    << held.steps << ", axis " << k;
    }
  }
}

TEST(MujocoWorld, PickAndPlaceFingersOpenAndCloseAsTheReference) {
  OPTIONHER_REQUIRE_MUJOCO_ASSETS();
  const auto env = MakeFetch("FetchPickAndPlace", MujocoParams());
  env->Reset(0);
  // From closed, a[3] = +1 reaches 0.0407 after one step and the 0.05 limit after two (the soft
  // limit lets the finger 1.6 mm past it).
  const auto opening = Hold(*env, {0, 0, 0, 1}, 3);
  EXPECT_NEAR(ObsView(opening[0]).fingers[0], 0.0407, 0.001);
  EXPECT_NEAR(ObsView(opening[1]).fingers[0], 0.05, 0.002);
  EXPECT_NEAR(ObsView(opening[2]).fingers[1], 0.05, 0.002);
  // From open, a[3] = -1 gives 0.040, 0.018, then about closed.
  const auto closing = Hold(*env, {0, 0, 0, -1}, 3);
  EXPECT_NEAR(ObsView(closing[0]).fingers[0], 0.040, 0.002);
  EXPECT_NEAR(ObsView(closing[1]).fingers[0], 0.018, 0.002);
  EXPECT_NEAR(ObsView(closing[2]).fingers[0], 0.0, 0.002);
}

TEST(MujocoWorld, BlockedFingersStayShut) {
  OPTIONHER_REQUIRE_MUJOCO_ASSETS();
  const auto env = MakeFetch("FetchPush", MujocoParams());
  env->Reset(0);
  for (const auto& obs : Hold(*env, {0.3, -0.2, 0.1, 1}, 5)) {
    EXPECT_EQ(ObsView(obs).fingers[0], 0.0);
    EXPECT_EQ(ObsView(obs).fingers[1], 0.0);
  }
}

TEST(MujocoWorld, BothEnginesDrawTheSameGoalsAndObjectStarts) {
  OPTIONHER_REQUIRE_MUJOCO_ASSETS();
  for (const char* name : {"FetchPush", "FetchSlide"}) {
    const auto bullet = MakeFetch(name, {{"object_placement", "per_episode"}});
    const auto mujoco = MakeFetch(name, MujocoParams({{"object_placement", "per_episode"}}));
    for (uint64_t seed = 0; seed < 5; ++seed) {
      const ObsView b(bullet->Reset(seed));
      const ObsView m(mujoco->Reset(seed));
      EXPECT_EQ(b.goal, m.goal) << name;
      // Bullet keeps positions in single precision.
      EXPECT_NEAR(b.object[0], m.object[0], 1e-6) << name;
      EXPECT_NEAR(b.object[1], m.object[1], 1e-6) << name;
    }
  }
}

TEST(MujocoWorld, EveryResetStartsFromTheSameSetUpState) {
  OPTIONHER_REQUIRE_MUJOCO_ASSETS();
  const auto env = MakeFetch("FetchPickAndPlace", MujocoParams());
  const GoalObs first = env->Reset(3);
  Hold(*env, {0.5, -1, -1, -1}, 20);
  EXPECT_EQ(env->Reset(3).observation, first.observation);
}

TEST(MujocoSettings, RunsTheModelsOwnTiming) {
  OPTIONHER_REQUIRE_MUJOCO_ASSETS();
  const FetchSettings s = MakeFetch("FetchPush", MujocoParams())->settings();
  EXPECT_EQ(s.engine, kMujocoEngine);
  EXPECT_EQ(s.substeps, 20);
  EXPECT_DOUBLE_EQ(s.dt, 0.002);
  EXPECT_EQ(s.solver_iterations, 100);
  EXPECT_DOUBLE_EQ(s.drive_gain, 1.0);
  // Spelling out the MuJoCo timing is fine; any Bullet timing is an error, not silently ignored.
  EXPECT_NO_THROW(MakeEnv("FetchPush", MujocoParams({{"substeps", 20}, {"dt", 0.002}, {"solver_iterations", 100}})));
  for (const auto& bad : {nlohmann::json{{"substeps", 40}, {"dt", 0.001}}, nlohmann::json{{"solver_iterations", 50}},
                          nlohmann::json{{"drive_gain", 0.8}}, nlohmann::json{{"object_contact_stiffness", 2e5}},
                          nlohmann::json{{"arm_fold_reach", 0.0}}, nlohmann::json{{"arm_max_pan", 0.95}},
                          nlohmann::json{{"object_rolling_friction", 0.003}},
                          nlohmann::json{{"object_friction_cone", "pyramidal"}},
                          nlohmann::json{{"weld_object_rejection", 0.95}}}) {
    try {
      MakeEnv("FetchPush", MujocoParams(bad));
      ADD_FAILURE() << "expected a UserError for " << bad.dump();
    } catch (const UserError& e) {
      EXPECT_NE(std::string(e.what()).find("Bullet engine only"), std::string::npos) << e.what();
    }
  }
}

// object_contact_timeconst is MuJoCo's (its soft contacts): an error on Bullet and below twice the
// timestep, recorded in the settings only when set.
TEST(MujocoSettings, TheObjectContactTimeConstantIsMujocosOwn) {
  OPTIONHER_REQUIRE_MUJOCO_ASSETS();
  const auto plain = MakeFetch("FetchPush", MujocoParams());
  EXPECT_FALSE(SettingsToJson(plain->settings(), plain->task()).contains("object_contact_timeconst"));
  const auto stiff = MakeFetch("FetchPush", MujocoParams({{"object_contact_timeconst", 0.004}}));
  EXPECT_EQ(SettingsToJson(stiff->settings(), stiff->task())["object_contact_timeconst"], 0.004);
  const auto message = [](const nlohmann::json& params) {
    try {
      MakeEnv("FetchPush", params);
    } catch (const UserError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message(MujocoParams({{"object_contact_timeconst", 0.003}})).find("twice"), std::string::npos);
  EXPECT_NE(message({{"object_contact_timeconst", 0.004}}).find("MuJoCo engine only"), std::string::npos);
  EXPECT_THROW(MakeEnv("FetchReach", MujocoParams({{"object_contact_timeconst", 0.004}})), UserError);  // no object
}

// The message of the UserError that building FetchPush with these parameters throws.
std::string BuildError(const nlohmann::json& params) {
  try {
    MakeEnv("FetchPush", params);
  } catch (const UserError& e) {
    return e.what();
  }
  return "(no error)";
}

// Sets an environment variable for the lifetime of a test ("" unsets it), then puts it back.
class ScopedVariable {
 public:
  ScopedVariable(const char* name, const std::string& value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    if (value.empty()) {
      ::unsetenv(name);
    } else {
      ::setenv(name, value.c_str(), 1);
    }
  }
  ~ScopedVariable() {
    if (old_) {
      ::setenv(name_, old_->c_str(), 1);
    } else {
      ::unsetenv(name_);
    }
  }

 private:
  const char* name_;
  std::optional<std::string> old_;
};

TEST(MujocoSettings, AnEmptyModelDirMeansTheEnvironmentVariable) {
  OPTIONHER_REQUIRE_MUJOCO_ASSETS();
  const ScopedVariable assets(kFetchAssetsVariable, testing::MujocoTestAssets());
  const auto env = MakeFetch("FetchReach", {{"engine", "mujoco"}});
  EXPECT_EQ(env->settings().model_dir, testing::MujocoTestAssets());
  // Resolved manifests keep the empty default, so they do not depend on the machine.
  EXPECT_EQ(ResolveParams(FetchSchema(env->task()), {{"engine", "mujoco"}}, "env")["model_dir"], "");
}

TEST(MujocoSettings, MissingOrBrokenModelsAreUserErrors) {
  const ScopedVariable no_assets(kFetchAssetsVariable, "");
  const auto dir = std::filesystem::temp_directory_path() / ("optionher_mujoco_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir / "fetch");
  const std::string empty = BuildError({{"engine", "mujoco"}, {"model_dir", ""}});
  EXPECT_NE(empty.find("OPTIONHER_FETCH_ASSETS"), std::string::npos) << empty;
  const std::string missing = BuildError({{"engine", "mujoco"}, {"model_dir", dir.string()}});
  EXPECT_NE(missing.find("push.xml"), std::string::npos) << missing;
  EXPECT_NE(missing.find("OPTIONHER_FETCH_ASSETS"), std::string::npos) << missing;
  std::ofstream(dir / "fetch" / "push.xml") << "<mujoco><worldbody><geom type='nonsense'/></worldbody></mujoco>";
  const std::string broken = BuildError({{"engine", "mujoco"}, {"model_dir", dir.string()}});
  EXPECT_NE(broken.find("MuJoCo cannot load"), std::string::npos) << broken;
  EXPECT_NE(broken.find("nonsense"), std::string::npos) << "MuJoCo's own message is quoted: " << broken;
  std::ofstream(dir / "fetch" / "push.xml") << "<mujoco><worldbody><geom size='1' type='sphere'/></worldbody></mujoco>";
  const std::string foreign = BuildError({{"engine", "mujoco"}, {"model_dir", dir.string()}});
  EXPECT_NE(foreign.find("robot0:grip"), std::string::npos) << foreign;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace optionher::fetch
