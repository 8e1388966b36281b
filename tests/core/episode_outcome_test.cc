#include "core/episode_outcome.h"

#include <gtest/gtest.h>

namespace optionher {
namespace {

StepResult Last(std::vector<double> achieved, std::vector<double> desired, bool is_success) {
  StepResult step;
  step.obs.achieved_goal = std::move(achieved);
  step.obs.desired_goal = std::move(desired);
  step.is_success = is_success;
  return step;
}

TEST(ScoreEpisode, SuccessIsTheFinalDistanceAgainstThePaperThreshold) {
  EnvSpec spec;
  spec.goal_dim = 2;
  spec.paper_success_threshold = 0.07;
  const EpisodeOutcome near = ScoreEpisode(spec, Last({0.0, 0.0}, {0.06, 0.0}, false), -12.0, 50);
  EXPECT_TRUE(near.success_paper);
  EXPECT_FALSE(near.success_env);
  EXPECT_EQ(near.episode_return, -12.0);
  EXPECT_EQ(near.length, 50);
  EXPECT_FALSE(ScoreEpisode(spec, Last({0.0, 0.0}, {0.05, 0.05}, true), 0.0, 1).success_paper);
  EXPECT_TRUE(ScoreEpisode(spec, Last({0.0, 0.0}, {0.05, 0.05}, true), 0.0, 1).success_env);
}

TEST(AddEpisodeMetrics, MeansWithAPrefixAndNothingButTheCountWithoutEpisodes) {
  nlohmann::json m = nlohmann::json::object();
  AddEpisodeMetrics({{-10.0, 50, true, false}, {-20.0, 50, false, true}}, "eval_", "", &m);
  EXPECT_EQ(m, (nlohmann::json{{"eval_success_paper", 0.5}, {"eval_success_env", 0.5}, {"eval_episode_return", -15.0}}));
  nlohmann::json none = nlohmann::json::object();
  AddEpisodeMetrics({}, "", "episodes", &none);
  EXPECT_EQ(none, (nlohmann::json{{"episodes", 0}}));
}

}  // namespace
}  // namespace optionher
