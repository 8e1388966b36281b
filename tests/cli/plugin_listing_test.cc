// Every plugin registered anywhere in the tree shows up in `optionher list`: catches a
// registration dropped by the linker or a folder left out of the build.
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/command.h"

namespace {

// (kind, name) of every `PluginInfo{"kind", "name", ...}` registered outside tests.
std::set<std::pair<std::string, std::string>> RegisteredInSources(int* registrations) {
  std::set<std::pair<std::string, std::string>> found;
  const std::regex info(R"re(PluginInfo\s*\{\s*"(\w+)"\s*,\s*"([^"]+)")re");
  *registrations = 0;
  for (const char* root : {"envs", "plugins"}) {
    const auto dir = std::filesystem::path(OPTIONHER_SOURCE_DIR) / root;
    if (!std::filesystem::exists(dir)) continue;
    for (const auto& e : std::filesystem::recursive_directory_iterator(dir)) {
      const std::string file = e.path().filename().string();
      if (e.path().extension() != ".cc" || file.find("_test") != std::string::npos ||
          e.path().string().find("/testing/") != std::string::npos) {
        continue;
      }
      std::stringstream ss;
      ss << std::ifstream(e.path()).rdbuf();
      const std::string text = ss.str();
      for (size_t pos = text.find("OPTIONHER_REGISTER("); pos != std::string::npos;
           pos = text.find("OPTIONHER_REGISTER(", pos + 1)) {
        ++*registrations;
      }
      for (std::sregex_iterator it(text.begin(), text.end(), info), end; it != end; ++it) {
        found.insert({(*it)[1], (*it)[2]});
      }
    }
  }
  return found;
}

TEST(PluginListing, ListShowsEveryPluginInTheTree) {
  int registrations = 0;
  const auto expected = RegisteredInSources(&registrations);
  const auto listed = nlohmann::json::parse(optionher::testing::RunCommand(std::string(OPTIONHER_BINARY) + " list --json").output);
  std::set<std::pair<std::string, std::string>> names;
  for (const auto& p : listed) names.insert({p["kind"].get<std::string>(), p["name"].get<std::string>()});
  for (const auto& e : expected) EXPECT_TRUE(names.count(e)) << e.first << " '" << e.second << "' is not listed";
  EXPECT_EQ(static_cast<int>(listed.size()), registrations)
      << "the number of OPTIONHER_REGISTER lines differs from the number of listed plugins";
  // The plugins the paper's experiments need, by name.
  for (const auto& [kind, name] : std::vector<std::pair<std::string, std::string>>{
           {"env", "FetchReach"}, {"env", "FetchPush"}, {"env", "FetchSlide"}, {"env", "FetchPickAndPlace"},
           {"env", "BitFlipping"}, {"algorithm", "moc"}, {"algorithm", "ioc"}, {"wrapper", "her"},
           {"wrapper", "2her"}, {"relabel", "future"}, {"relabel", "future_paper"}, {"relabel", "final"},
           {"relabel", "episode"}, {"executor", "local"}, {"executor", "slurm"}}) {
    EXPECT_TRUE(names.count({kind, name})) << kind << " '" << name << "' is missing";
  }
}

}  // namespace
