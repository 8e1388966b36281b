// Every manifest shipped in experiments/ validates, sweep cells included: the manifests behind
// the paper's numbers must never rot when a plugin's parameters change.
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

namespace {

int ValidateExitCode(const std::string& manifest, std::string* output) {
  const std::string cmd = std::string(OPTIONHER_BINARY) + " validate " + manifest + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  char buf[4096];
  while (size_t n = fread(buf, 1, sizeof buf, pipe)) output->append(buf, n);
  const int status = pclose(pipe);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(Experiments, EveryShippedManifestValidates) {
  int count = 0;
  const auto root = std::filesystem::path(OPTIONHER_SOURCE_DIR) / "experiments";
  for (const auto& e : std::filesystem::recursive_directory_iterator(root)) {
    if (e.path().extension() != ".json") continue;
    std::string output;
    EXPECT_EQ(ValidateExitCode(e.path().string(), &output), 0) << e.path() << ": " << output;
    ++count;
  }
  // quickstart, four paper tasks, four ablations.
  EXPECT_GE(count, 9);
}

}  // namespace
