// Same seed + same actions ⇒ bitwise-identical observations: across resets, across env
// instances, and across processes, on both physics engines.
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <tuple>

#include <gtest/gtest.h>

#include "core/rng.h"
#include "envs/fetch/fetch_test_support.h"
#include "envs/fetch/mujoco_test_support.h"
#include "envs/fetch/rollout.h"

namespace optionher::fetch {
namespace {

using testing::MakeFetch;

// The digest of three consecutive episodes under seeded random actions.
std::string ThreeEpisodeDigest(GoalEnv& env, uint64_t seed) {
  ObservationDigest digest;
  Rng actions = Rng::Stream(seed, "test.actions");
  digest.Add(env.Reset(seed));
  for (int episode = 0; episode < 3; ++episode) {
    if (episode > 0) digest.Add(env.Reset());
    for (int t = 0; t < 50; ++t) {
      digest.Add(env.Step({actions.Uniform(-1, 1), actions.Uniform(-1, 1), actions.Uniform(-1, 1),
                           actions.Uniform(-1, 1)})
                     .obs);
    }
  }
  return digest.Hex();
}

// The env parameters of a determinism case: per-episode object placement, on `engine`.
nlohmann::json CaseParams(const std::string& task, const std::string& engine) {
  nlohmann::json params =
      task == "FetchReach" ? nlohmann::json::object() : nlohmann::json{{"object_placement", "per_episode"}};
  return engine == kMujocoEngine ? testing::MujocoParams(params) : params;
}

class FetchDeterminismTest : public ::testing::TestWithParam<std::tuple<std::string, std::string>> {};

TEST_P(FetchDeterminismTest, SameSeedSameObservations) {
  const auto& [task, engine] = GetParam();
  if (engine == kMujocoEngine) OPTIONHER_REQUIRE_MUJOCO_ASSETS();
  const nlohmann::json params = CaseParams(task, engine);
  const auto a = MakeFetch(task, params);
  const auto b = MakeFetch(task, params);
  const std::string digest = ThreeEpisodeDigest(*a, 21);
  EXPECT_EQ(ThreeEpisodeDigest(*b, 21), digest);   // another instance
  EXPECT_EQ(ThreeEpisodeDigest(*a, 21), digest);   // the same instance, re-seeded after use
  EXPECT_NE(ThreeEpisodeDigest(*a, 22), digest);   // and the digest does depend on the seed
}

INSTANTIATE_TEST_SUITE_P(AllTasks, FetchDeterminismTest,
                         ::testing::Combine(::testing::Values("FetchReach", "FetchPush", "FetchSlide",
                                                              "FetchPickAndPlace"),
                                            ::testing::Values(kBulletEngine, kMujocoEngine)),
                         [](const auto& info) {
                           return std::get<0>(info.param) + "_" + std::get<1>(info.param);
                         });

// Rolling friction and the pyramidal cone (process-wide Bullet callbacks, per-body flags) keep
// episodes reproducible, and they do change them.
TEST(FetchDeterminism, MujocoLikeObjectFrictionIsReproducible) {
  for (const char* task : {"FetchPush", "FetchSlide", "FetchPickAndPlace"}) {
    nlohmann::json params = CaseParams(task, kBulletEngine);
    params["object_rolling_friction"] = 0.003;
    params["object_friction_cone"] = "pyramidal";
    const auto a = MakeFetch(task, params);
    const auto b = MakeFetch(task, params);
    const std::string digest = ThreeEpisodeDigest(*a, 21);
    EXPECT_EQ(ThreeEpisodeDigest(*b, 21), digest) << task;
    EXPECT_NE(ThreeEpisodeDigest(*MakeFetch(task, CaseParams(task, kBulletEngine)), 21), digest) << task;
  }
}

TEST(FetchDeterminism, ADriveThatHoldsAgainstTheObjectIsReproducible) {
  for (const char* task : {"FetchPush", "FetchPickAndPlace"}) {
    nlohmann::json params = CaseParams(task, kBulletEngine);
    params["weld_object_rejection"] = 0.95;
    const std::string digest = ThreeEpisodeDigest(*MakeFetch(task, params), 21);
    EXPECT_EQ(ThreeEpisodeDigest(*MakeFetch(task, params), 21), digest) << task;
    // These Push episodes touch the block; the PickAndPlace ones never reach it.
    if (std::string(task) == "FetchPush") {
      EXPECT_NE(ThreeEpisodeDigest(*MakeFetch(task, CaseParams(task, kBulletEngine)), 21), digest);
    }
  }
}

std::string ReadAll(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// Two separate `optionher rollout` processes write byte-identical trajectories, whose observation
// digest is also what this process computes for the same episode.
class FetchDeterminismAcrossProcesses : public ::testing::TestWithParam<std::string> {};

TEST_P(FetchDeterminismAcrossProcesses, RolloutsAgree) {
  if (GetParam() == kMujocoEngine) OPTIONHER_REQUIRE_MUJOCO_ASSETS();
  const nlohmann::json params = CaseParams("FetchPickAndPlace", GetParam());
  const std::string dir = ::testing::TempDir() + "fetch_determinism_" + GetParam();
  for (const char* run : {"a", "b"}) {
    const std::string command = std::string(OPTIONHER_BINARY) +
                                " rollout --env FetchPickAndPlace --policy random --seed 5 --params '" +
                                params.dump() + "' --out " + dir + "/" + run + " > /dev/null";
    ASSERT_EQ(std::system(command.c_str()), 0) << command;
  }
  const std::string a = ReadAll(dir + "/a/trajectory.json");
  ASSERT_FALSE(a.empty());
  EXPECT_EQ(a, ReadAll(dir + "/b/trajectory.json"));

  const auto env = MakeFetch("FetchPickAndPlace", params);
  const nlohmann::json here = RecordRollout(*env, "random", 5);
  EXPECT_EQ(nlohmann::json::parse(a)["observation_digest"], here["observation_digest"]);
}

INSTANTIATE_TEST_SUITE_P(BothEngines, FetchDeterminismAcrossProcesses,
                         ::testing::Values(kBulletEngine, kMujocoEngine));

}  // namespace
}  // namespace optionher::fetch
