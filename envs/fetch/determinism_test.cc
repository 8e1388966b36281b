// Same seed + same actions ⇒ bitwise-identical observations: across resets, across env
// instances, and across processes.
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "core/rng.h"
#include "envs/fetch/fetch_test_support.h"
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

class FetchDeterminismTest : public ::testing::TestWithParam<std::string> {};

TEST_P(FetchDeterminismTest, SameSeedSameObservations) {
  const nlohmann::json params =
      GetParam() == "FetchReach" ? nlohmann::json::object() : nlohmann::json{{"object_placement", "per_episode"}};
  const auto a = MakeFetch(GetParam(), params);
  const auto b = MakeFetch(GetParam(), params);
  const std::string digest = ThreeEpisodeDigest(*a, 21);
  EXPECT_EQ(ThreeEpisodeDigest(*b, 21), digest);   // another instance
  EXPECT_EQ(ThreeEpisodeDigest(*a, 21), digest);   // the same instance, re-seeded after use
  EXPECT_NE(ThreeEpisodeDigest(*a, 22), digest);   // and the digest does depend on the seed
}

INSTANTIATE_TEST_SUITE_P(AllTasks, FetchDeterminismTest,
                         ::testing::Values("FetchReach", "FetchPush", "FetchSlide", "FetchPickAndPlace"));

std::string ReadAll(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// Two separate `optionher rollout` processes write byte-identical trajectories, whose observation
// digest is also what this process computes for the same episode.
TEST(FetchDeterminism, AcrossProcesses) {
  const std::string dir = ::testing::TempDir() + "fetch_determinism";
  for (const char* run : {"a", "b"}) {
    const std::string command = std::string(OPTIONHER_BINARY) +
                                " rollout --env FetchPickAndPlace --policy random --seed 5 --params "
                                "'{\"object_placement\": \"per_episode\"}' --out " +
                                dir + "/" + run + " > /dev/null";
    ASSERT_EQ(std::system(command.c_str()), 0) << command;
  }
  const std::string a = ReadAll(dir + "/a/trajectory.json");
  ASSERT_FALSE(a.empty());
  EXPECT_EQ(a, ReadAll(dir + "/b/trajectory.json"));

  const auto env = MakeFetch("FetchPickAndPlace", {{"object_placement", "per_episode"}});
  const nlohmann::json here = RecordRollout(*env, "random", 5);
  EXPECT_EQ(nlohmann::json::parse(a)["observation_digest"], here["observation_digest"]);
}

}  // namespace
}  // namespace optionher::fetch
