#include "envs/fetch/fetch_settings.h"

#include <gtest/gtest.h>

#include "core/errors.h"
#include "envs/fetch/fetch_geometry.h"
#include "envs/fetch/fetch_test_support.h"

namespace optionher::fetch {
namespace {

using testing::MakeFetch;

TEST(FetchSettings, DefaultsAreTheFastMode) {
  const auto env = MakeFetch("FetchPush");
  const FetchSettings& s = env->settings();
  EXPECT_EQ(s.object_placement, ObjectPlacement::kFixed);
  EXPECT_EQ(s.substeps, 10);
  EXPECT_DOUBLE_EQ(s.dt, 0.004);
  EXPECT_EQ(s.solver_iterations, 20);
  EXPECT_DOUBLE_EQ(s.drive_gain, 1.0);  // the reference's 5 cm per unit action
}

TEST(FetchSettings, ExplicitGainIsKept) {
  EXPECT_DOUBLE_EQ(MakeFetch("FetchReach", {{"drive_gain", 0.5}})->settings().drive_gain, 0.5);
}

TEST(FetchSettings, ReferenceModeIsAccepted) {
  const auto env = MakeFetch("FetchSlide", {{"substeps", 20}, {"dt", 0.002}, {"object_placement", "per_episode"}});
  EXPECT_EQ(env->settings().substeps, 20);
  EXPECT_EQ(env->settings().object_placement, ObjectPlacement::kPerEpisode);
}

TEST(FetchSettings, ControlPeriodMustStayAt40Ms) {
  try {
    MakeEnv("FetchPush", {{"substeps", 10}, {"dt", 0.002}});
    FAIL() << "expected a UserError";
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("control period"), std::string::npos) << e.what();
  }
  EXPECT_THROW(MakeEnv("FetchReach", {{"substeps", 20}}), UserError);
}

TEST(FetchSettings, OutOfRangeValuesFailValidation) {
  for (const auto& bad : {nlohmann::json{{"substeps", 0}}, nlohmann::json{{"dt", -0.004}}, nlohmann::json{{"dt", 0.5}},
                          nlohmann::json{{"solver_iterations", 0}}, nlohmann::json{{"drive_gain", 0.0}},
                          nlohmann::json{{"drive_gain", 3.0}}, nlohmann::json{{"object_placement", "random"}},
                          nlohmann::json{{"substeps", 10.5}}}) {
    EXPECT_THROW(MakeEnv("FetchPickAndPlace", bad), ValidationError) << bad.dump();
  }
}

TEST(FetchSettings, ReachHasNoObjectPlacement) {
  EXPECT_THROW(MakeEnv("FetchReach", {{"object_placement", "fixed"}}), ValidationError);
}

TEST(FetchSettings, ObjectContactsAreRigidUnlessASpringIsGiven) {
  EXPECT_DOUBLE_EQ(MakeFetch("FetchPush")->settings().object_contact_stiffness, 0.0);
  const auto soft = MakeFetch("FetchPush", {{"object_contact_stiffness", 2e5}, {"object_contact_damping", 1260}});
  EXPECT_DOUBLE_EQ(soft->settings().object_contact_stiffness, 2e5);
  EXPECT_DOUBLE_EQ(soft->settings().object_contact_damping, 1260);
  // Damping without a spring means nothing: refused, not ignored.
  EXPECT_THROW(MakeEnv("FetchSlide", {{"object_contact_damping", 100}}), UserError);
  EXPECT_THROW(MakeEnv("FetchPush", {{"object_contact_stiffness", -1}}), ValidationError);
  EXPECT_THROW(MakeEnv("FetchReach", {{"object_contact_stiffness", 2e5}}), ValidationError);  // no object
}

TEST(FetchSettings, ObjectTableFrictionIsBulletsOwnUnlessAskedForAndRecordedOnlyWhenChanged) {
  const auto plain = MakeFetch("FetchPush");
  EXPECT_DOUBLE_EQ(plain->settings().object_rolling_friction, 0.0);
  EXPECT_FALSE(plain->settings().object_pyramidal_friction);
  const Json plain_recorded = SettingsToJson(plain->settings(), plain->task());
  EXPECT_FALSE(plain_recorded.contains("object_rolling_friction"));
  EXPECT_FALSE(plain_recorded.contains("object_friction_cone"));
  const auto rolling = MakeFetch("FetchSlide", {{"object_rolling_friction", 0.003}, {"object_friction_cone", "pyramidal"}});
  const Json recorded = SettingsToJson(rolling->settings(), rolling->task());
  EXPECT_EQ(recorded["object_rolling_friction"], 0.003);
  EXPECT_EQ(recorded["object_friction_cone"], "pyramidal");
  EXPECT_THROW(MakeEnv("FetchPush", {{"object_rolling_friction", -0.001}}), ValidationError);
  EXPECT_THROW(MakeEnv("FetchPush", {{"object_friction_cone", "elliptic"}}), ValidationError);
  EXPECT_THROW(MakeEnv("FetchReach", {{"object_rolling_friction", 0.003}}), ValidationError);  // no object
  // A snapshot of a rolling-friction episode does not restore into a rigid one.
  rolling->Reset(1);
  rolling->Step({0.2, 0.1, 0.0, 0.0});
  auto other = MakeFetch("FetchSlide");
  EXPECT_THROW(other->Restore(rolling->Snapshot()), UserError);
}

TEST(FetchSettings, TheDriveIgnoresTheObjectUnlessAskedAndTheShareIsRecordedOnlyWhenOn) {
  const auto plain = MakeFetch("FetchPush");
  EXPECT_DOUBLE_EQ(plain->settings().weld_object_rejection, 0.0);
  EXPECT_FALSE(SettingsToJson(plain->settings(), plain->task()).contains("weld_object_rejection"));
  const auto held = MakeFetch("FetchPickAndPlace", {{"weld_object_rejection", 0.95}});
  EXPECT_EQ(SettingsToJson(held->settings(), held->task())["weld_object_rejection"], 0.95);
  EXPECT_THROW(MakeEnv("FetchPush", {{"weld_object_rejection", 1.0}}), ValidationError);  // would never settle
  EXPECT_THROW(MakeEnv("FetchPush", {{"weld_object_rejection", -0.1}}), ValidationError);
  EXPECT_THROW(MakeEnv("FetchReach", {{"weld_object_rejection", 0.95}}), ValidationError);  // no object
  held->Reset(1);
  held->Step({0.2, 0.1, 0.0, 0.0});
  EXPECT_THROW(MakeFetch("FetchPickAndPlace")->Restore(held->Snapshot()), UserError);
}

TEST(FetchSettings, TheArmWorkspaceIsRecordedAndRunsFromBeforeItAreNotRestoredIntoIt) {
  const auto env = MakeFetch("FetchPush");
  EXPECT_DOUBLE_EQ(env->settings().arm_fold_reach, kArmFoldReach);
  EXPECT_DOUBLE_EQ(env->settings().arm_max_pan, kArmMaxPan);
  const Json recorded = SettingsToJson(env->settings(), env->task());
  EXPECT_EQ(recorded["arm_fold_reach"], kArmFoldReach);
  EXPECT_EQ(recorded["arm_max_pan"], kArmMaxPan);
  EXPECT_THROW(MakeEnv("FetchReach", {{"arm_max_pan", 0.0}}), ValidationError);
  EXPECT_THROW(MakeEnv("FetchReach", {{"arm_fold_reach", -0.1}}), ValidationError);

  // A snapshot taken before the parameters existed lacks them: it ran the old workspace, so it
  // does not restore into today's default, and the env is left as it was.
  env->Reset(3);
  env->Step({0.3, -0.2, 0.1, 0.0});
  Json old = env->Snapshot();
  old["settings"].erase("arm_fold_reach");
  old["settings"].erase("arm_max_pan");
  const Json before = env->Snapshot();
  EXPECT_THROW(env->Restore(old), UserError);
  EXPECT_EQ(env->Snapshot(), before);
  // Into an env given that old workspace it restores, and continues as the original did.
  const auto legacy = MakeFetch("FetchPush", {{"arm_fold_reach", kLegacyArmFoldReach}, {"arm_max_pan", kLegacyArmMaxPan}});
  legacy->Reset(3);
  legacy->Step({0.3, -0.2, 0.1, 0.0});
  const Json legacy_snapshot = legacy->Snapshot();
  EXPECT_FALSE(legacy_snapshot["settings"].contains("arm_fold_reach"));
  const auto restored = MakeFetch("FetchPush", {{"arm_fold_reach", 0.0}, {"arm_max_pan", 0.95}});
  EXPECT_NO_THROW(restored->Restore(legacy_snapshot));
  EXPECT_EQ(restored->Step({-1, 0, 0, 0}).obs.observation, legacy->Step({-1, 0, 0, 0}).obs.observation);
}

TEST(FetchSettings, TheObjectsJointDampingIsTheReferenceModelsAndBulletRunsFromBeforeItHadNone) {
  const auto env = MakeFetch("FetchPush");
  EXPECT_DOUBLE_EQ(env->settings().object_joint_damping, geometry::kObjectJointDamping);
  EXPECT_EQ(SettingsToJson(env->settings(), env->task())["object_joint_damping"], geometry::kObjectJointDamping);
  EXPECT_THROW(MakeEnv("FetchPush", {{"object_joint_damping", -0.01}}), ValidationError);
  EXPECT_THROW(MakeEnv("FetchReach", {{"object_joint_damping", 0.01}}), ValidationError);  // no object
  // What a Bullet run recorded before the parameter ran with: no damping. Such a run's snapshots
  // lack the key, and restore only into an env without damping.
  const ParamSpec* spec = nullptr;
  const Schema schema = FetchSchema(env->task());
  for (const auto& p : schema) {
    if (p.name == "object_joint_damping") spec = &p;
  }
  ASSERT_NE(spec, nullptr);
  EXPECT_EQ(ValueWhenUnrecorded(*spec, Json(kBulletEngine)), 0.0);
  EXPECT_EQ(ValueWhenUnrecorded(*spec, Json(kMujocoEngine)), geometry::kObjectJointDamping);
  const auto undamped = MakeFetch("FetchSlide", {{"object_joint_damping", 0.0}});
  EXPECT_FALSE(SettingsToJson(undamped->settings(), undamped->task()).contains("object_joint_damping"));
  undamped->Reset(2);
  undamped->Step({0.2, 0.1, 0.0, 0.0});
  EXPECT_THROW(MakeFetch("FetchSlide")->Restore(undamped->Snapshot()), UserError);
  EXPECT_NO_THROW(MakeFetch("FetchSlide", {{"object_joint_damping", 0.0}})->Restore(undamped->Snapshot()));
}

}  // namespace
}  // namespace optionher::fetch
