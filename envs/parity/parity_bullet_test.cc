// The parity pipeline on Bullet alone (no model files needed): the same engine twice must give
// bit-identical rows, two modes must differ where physics differs, and the command's exit codes
// and files follow its contract.
#include <cmath>

#include <gtest/gtest.h>

#include "core/atomic_file.h"
#include "core/errors.h"
#include "envs/parity/parity_suite.h"
#include "tests/core/test_dir.h"
#include "tests/support/command.h"

namespace optionher::parity {
namespace {

ProbeSettings Small() {
  ProbeSettings s;
  s.episodes = 8;
  s.blowup_episodes = 8;
  return s;
}

TEST(ParityBullet, TheSameEngineTwiceGivesIdenticalRows) {
  for (const char* env : {"FetchPush", "FetchPickAndPlace"}) {
    const auto table = RunParity(env, {"bullet", {}}, {"bullet", {}}, Small());
    EXPECT_GT(table.rows.size(), 50u);
    EXPECT_EQ(table.Count(RowStatus::kFail), 0) << FormatMarkdown(table);
    for (const auto& row : table.rows) {
      // Bit for bit, NaN included (a statistic neither run has, e.g. no episode within 5 cm).
      ASSERT_EQ(row.reference.size(), row.candidate.size());
      for (size_t i = 0; i < row.reference.size(); ++i) {
        EXPECT_TRUE(row.reference[i] == row.candidate[i] || (std::isnan(row.reference[i]) && std::isnan(row.candidate[i])))
            << env << " " << row.id;
      }
    }
  }
}

TEST(ParityBullet, TwoTimestepModesAgreeOnFreeSpaceMotion) {
  const auto table = RunParity("FetchReach", {"bullet 20x2ms", {{"substeps", 20}, {"dt", 0.002}}}, {"bullet", {}},
                               Small(), {"workspace"});
  ASSERT_NE(table.Find("workspace/+z/t=50"), nullptr);
  EXPECT_EQ(table.Find("workspace/+z/t=50")->Status(), RowStatus::kPass);
  EXPECT_EQ(table.Find("velocity/held_x/steady/ratio"), nullptr);  // not asked for
}

// Without the object's joint damping the rigid block stops within ~8 mm once the gripper does;
// the reference model's damping (the default) lets it slide on about three times as far (MuJoCo:
// 23 mm), while the push itself carries it just as far.
TEST(ParityBullet, TheObjectsJointDampingLetsAKnockedBlockSlideOn) {
  const auto table = RunParity("FetchPush", {"bullet undamped", {{"object_joint_damping", 0.0}}}, {"bullet", {}},
                               Small(), {"pushes"});
  const auto* slide = table.Find("push/centred/az=0/slide_after_stop");
  const auto* travel = table.Find("push/centred/az=0/travel");
  ASSERT_NE(slide, nullptr);
  ASSERT_NE(travel, nullptr);
  EXPECT_GT(slide->candidate[0], 2.0 * slide->reference[0]);
  EXPECT_NEAR(travel->candidate[0], travel->reference[0], 0.05 * travel->reference[0]);
}

// On the undamped block, soft contacts had the same effect (docs/ENVS.md, "Soft object contacts").
TEST(ParityBullet, SoftObjectContactsLetAnUndampedKnockedBlockSlideOn) {
  const auto table = RunParity(
      "FetchPush", {"bullet rigid", {{"object_joint_damping", 0.0}}},
      {"bullet soft", {{"object_joint_damping", 0.0}, {"object_contact_stiffness", 2e5}, {"object_contact_damping", 1260}}},
      Small(), {"pushes"});
  const auto* slide = table.Find("push/centred/az=0/slide_after_stop");
  const auto* travel = table.Find("push/centred/az=0/travel");
  ASSERT_NE(slide, nullptr);
  ASSERT_NE(travel, nullptr);
  EXPECT_GT(slide->candidate[0], 2.0 * slide->reference[0]);
  EXPECT_NEAR(travel->candidate[0], travel->reference[0], 0.05 * travel->reference[0]);
}

TEST(ParityBullet, BadInputIsAUserError) {
  EXPECT_THROW(RunParity("FetchPushh", {"a", {}}, {"b", {}}, Small()), UserError);
  EXPECT_THROW(RunParity("BitFlipping", {"a", {}}, {"b", {}}, Small()), UserError);
  EXPECT_THROW(RunParity("FetchPush", {"a", {}}, {"b", {}}, Small(), {"strikes"}), UserError);
  EXPECT_THROW(RunParity("FetchPush", {"a", {{"substeps", 7}}}, {"b", {}}, Small()), UserError);
  ProbeSettings none = Small();
  none.episodes = 0;
  EXPECT_THROW(RunParity("FetchPush", {"a", {}}, {"b", {}}, none), UserError);
}

TEST(ParityCommand, ExitCodesAndFiles) {
  using optionher::testing::RunOptionher;
  const std::string dir = optionher::testing::FreshTestDir();
  // A drive with a third of the tracking fails the motion rows: exit 3, files written.
  const auto failing = RunOptionher("parity --env FetchReach --episodes 4 --only velocity,workspace "
                                    "--reference '{}' --candidate '{\"drive_gain\": 0.3}' --out " +
                                    dir);
  EXPECT_EQ(failing.code, 3) << failing.output;
  EXPECT_NE(failing.output.find("FAIL"), std::string::npos);
  EXPECT_TRUE(FileExists(dir + "/FetchReach.md"));
  const auto json = nlohmann::json::parse(ReadFile(dir + "/FetchReach.json"));
  EXPECT_GT(json["summary"]["fail"].get<int>(), 0);
  EXPECT_EQ(json["candidate"]["params"]["drive_gain"], 0.3);
  // The same engine on both sides passes: exit 0, and --json prints the rows.
  const auto passing = RunOptionher("parity --env FetchReach --episodes 4 --only velocity --reference '{}' --json");
  EXPECT_EQ(passing.code, 0) << passing.output;
  EXPECT_NE(passing.output.find("\"velocity/held_x/steady/ratio\""), std::string::npos);
  // Bad input: exit 2 with a message, nothing written.
  for (const std::string args :
       {"--env FetchPushh --reference '{}'", "--env FetchReach --reference '[1]'",
        "--env FetchReach --reference '{}' --only pressing", "--env FetchReach --reference '{}' --episodes 0",
        "--env BitFlipping --reference '{}'", "--env FetchReach --reference '{\"substeps\": 7}'"}) {
    const auto bad = RunOptionher("parity " + args + " --out " + dir + "/bad");
    EXPECT_EQ(bad.code, 2) << args << "\n" << bad.output;
    EXPECT_NE(bad.output.find("error"), std::string::npos) << bad.output;
    EXPECT_FALSE(FileExists(dir + "/bad")) << args;
  }
}

}  // namespace
}  // namespace optionher::parity
