// ctest label `parity`: the parity table of every Fetch task, MuJoCo (reference) against Bullet
// (default mode), with the episode counts cut so the label runs in a few minutes. Every judged
// row is asserted against its tolerance, widened by kSigmas standard errors of the difference
// for the random-policy statistics (the cut counts have more sampling noise than the command's
// defaults, which `optionher parity` judges without that allowance). Rows in
// known_failing_rows.txt must fail; one that passes is reported so the list can be trimmed.
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <gtest/gtest.h>

#include "envs/fetch/mujoco_test_support.h"
#include "envs/parity/parity_suite.h"

namespace optionher::parity {
namespace {

constexpr double kSigmas = 2.0;
constexpr int kEpisodes = 200;
constexpr int kBlowupEpisodes = 400;

// "<env> <row id>" lines of known_failing_rows.txt, per env.
std::map<std::string, std::set<std::string>> KnownFailing() {
  std::ifstream in(std::string(OPTIONHER_SOURCE_DIR) + "/envs/parity/known_failing_rows.txt");
  EXPECT_TRUE(in) << "envs/parity/known_failing_rows.txt is missing";
  std::map<std::string, std::set<std::string>> out;
  for (std::string line; std::getline(in, line);) {
    line = line.substr(0, line.find('#'));
    std::istringstream words(line);
    std::string env, id, extra;
    if (!(words >> env)) continue;
    EXPECT_TRUE(words >> id && !(words >> extra)) << "known_failing_rows.txt: expected '<env> <row id>': " << line;
    out[env].insert(id);
  }
  return out;
}

class ParityEngines : public ::testing::TestWithParam<const char*> {};

TEST_P(ParityEngines, BulletMatchesMujocoWithinTolerance) {
  const std::string env = GetParam();
  // The model files: the build's OPTIONHER_FETCH_TEST_ASSETS (../shared/reference/mujoco_fetch_assets
  // next to the source tree), else $OPTIONHER_FETCH_ASSETS.
  OPTIONHER_REQUIRE_MUJOCO_ASSETS();
  const std::string model_dir = fetch::testing::MujocoTestAssets();
  ProbeSettings settings;
  settings.episodes = kEpisodes;
  settings.blowup_episodes = kBlowupEpisodes;
  const ParityTable table =
      RunParity(env, {"mujoco", {{"engine", "mujoco"}, {"model_dir", model_dir}}}, {"bullet", {}}, settings);
  std::set<std::string> known = KnownFailing()[env];
  for (const auto& row : table.rows) {
    const RowStatus status = row.Status(kSigmas);
    const std::string values = "reference " + FormatValue(row.reference, row.digits) + ", candidate " +
                               FormatValue(row.candidate, row.digits) + " " + row.unit + " (" + row.Comparison() +
                               "), tolerance " + row.tolerance.Describe(row.unit);
    const bool listed = known.erase(row.id) > 0;
    if (listed && status == RowStatus::kPass) {
      ADD_FAILURE() << env << " " << row.id << " now passes: remove it from envs/parity/known_failing_rows.txt; "
                    << values;
    } else if (!listed && status == RowStatus::kFail) {
      ADD_FAILURE() << env << " " << row.id << " fails: " << values;
    }
  }
  for (const auto& stale : known) ADD_FAILURE() << "known_failing_rows.txt lists " << env << " " << stale
                                                << ", which is not a row of the table";
  std::cout << FormatMarkdown(table);
}

INSTANTIATE_TEST_SUITE_P(FetchTasks, ParityEngines,
                         ::testing::Values("FetchReach", "FetchPush", "FetchSlide", "FetchPickAndPlace"),
                         [](const auto& info) { return std::string(info.param); });

}  // namespace
}  // namespace optionher::parity
