// ctest label `parity`: the parity table of every Fetch task, MuJoCo (reference) against Bullet
// (default mode), with the episode counts cut so the label runs in a few minutes. Every judged
// row is asserted against its tolerance, widened by kSigmas standard errors of the difference
// for the random-policy statistics (the cut counts have more sampling noise than the command's
// defaults, which `optionher parity` judges without that allowance). Rows in
// known_failing_rows.txt must fail; one that passes is reported so the list can be trimmed.
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <gtest/gtest.h>

#include "core/registry.h"
#include "envs/parity/parity_suite.h"

namespace optionher::parity {
namespace {

constexpr double kSigmas = 2.0;
constexpr int kEpisodes = 200;
constexpr int kBlowupEpisodes = 400;

// The model files: the project's reference copy next to the checkout, else OPTIONHER_FETCH_ASSETS.
std::string ModelDir() {
  const std::string shared = std::string(OPTIONHER_SOURCE_DIR) + "/../shared/reference/mujoco_fetch_assets";
  if (std::ifstream(shared + "/fetch/shared.xml")) return shared;
  const char* from_env = std::getenv("OPTIONHER_FETCH_ASSETS");
  if (from_env && std::ifstream(std::string(from_env) + "/fetch/shared.xml")) return from_env;
  return "";
}

bool HasEngineParameter(const std::string& env) {
  for (const auto& spec : Catalogue::Get().Find("env", env).schema) {
    if (spec.name == "engine") return true;
  }
  return false;
}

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
  const std::string model_dir = ModelDir();
  if (model_dir.empty()) {
    GTEST_SKIP() << "the MuJoCo Fetch model files are not at " << OPTIONHER_SOURCE_DIR
                 << "/../shared/reference/mujoco_fetch_assets; set OPTIONHER_FETCH_ASSETS to the "
                    "gymnasium_robotics/envs/assets folder of an installed gymnasium-robotics";
  }
  if (!HasEngineParameter(env)) GTEST_SKIP() << env << " has no 'engine' parameter: this build has no MuJoCo engine";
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
