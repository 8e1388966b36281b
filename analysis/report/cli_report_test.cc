// `optionher report` end to end: the binary's output equals the goldens, and bad input exits 2
// with a message.
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>

#include <gtest/gtest.h>

#include "tests/support/command.h"

#include "analysis/report/testing/synthetic_tree.h"
#include "core/atomic_file.h"
#include "tests/core/test_dir.h"

namespace optionher::report {
namespace {

struct Result {
  int code = -1;
  std::string out;  // stdout; stderr too when `with_stderr`
};

Result RunReport(const std::string& args, bool with_stderr = true) {
  const auto r = optionher::testing::RunCommand(std::string(OPTIONHER_BINARY) + " report " + args +
                                     (with_stderr ? " 2>&1" : " 2>/dev/null"));
  return {r.code, r.output};
}

std::string Golden(const std::string& name) {
  return ReadFile(std::string(OPTIONHER_SOURCE_DIR) + "/analysis/report/testdata/" + name);
}

constexpr const char* kGoldenFlags = " --window 2 --bootstrap-reps 2000 --seed 0";

TEST(ReportCli, OutputEqualsTheGoldens) {
  const std::string root = optionher::testing::FreshTestDir();
  testing::WriteGoldenTree(root + "/tree");
  const Result md = RunReport(root + "/tree" + kGoldenFlags, /*with_stderr=*/false);
  EXPECT_EQ(md.code, 0);
  EXPECT_EQ(md.out, Golden("golden.md"));
  // --out picks the format from the extension and writes the file.
  const Result tex = RunReport(root + "/tree" + kGoldenFlags + " --out " + root + "/table.tex");
  EXPECT_EQ(tex.code, 0) << tex.out;
  EXPECT_NE(tex.out.find("wrote " + root + "/table.tex"), std::string::npos) << tex.out;
  EXPECT_EQ(ReadFile(root + "/table.tex"), Golden("golden.tex"));
  const Result json = RunReport(root + "/tree" + kGoldenFlags + " --format json", false);
  EXPECT_EQ(json.out, Golden("golden.json"));
  const Result csv = RunReport(root + "/tree" + kGoldenFlags + " --format csv --out " + root + "/table.txt");
  EXPECT_EQ(ReadFile(root + "/table.txt"), Golden("golden.csv"));
}

TEST(ReportCli, BadInputExitsTwoWithAMessage) {
  const std::string root = optionher::testing::FreshTestDir();
  EXPECT_EQ(RunReport("--help").code, 0);
  const Result empty = RunReport(root);
  EXPECT_EQ(empty.code, 2);
  EXPECT_NE(empty.out.find("error: no runs under '" + root + "'"), std::string::npos) << empty.out;
  EXPECT_EQ(RunReport("").code, 2);  // DIR is required

  testing::WriteGoldenTree(root + "/tree");
  const std::string tree = root + "/tree";
  const Result format = RunReport(tree + " --format xml");
  EXPECT_EQ(format.code, 2);
  EXPECT_NE(format.out.find("unknown format 'xml'"), std::string::npos) << format.out;
  EXPECT_EQ(RunReport(tree + " --window 0").code, 2);
  EXPECT_EQ(RunReport(tree + " --bootstrap-reps 0").code, 2);
  EXPECT_EQ(RunReport(tree + " --seed -1").code, 2);
  const Result compare = RunReport(tree + " --compare MOC");
  EXPECT_EQ(compare.code, 2);
  EXPECT_NE(compare.out.find("expected X:Y"), std::string::npos) << compare.out;
  const Result unknown = RunReport(tree + " --compare MOC-HER:MOC-HRE --bootstrap-reps 10");
  EXPECT_EQ(unknown.code, 2);
  EXPECT_NE(unknown.out.find("Did you mean 'MOC-HER'?"), std::string::npos) << unknown.out;
  const Result python = RunReport(tree + " --plots " + root + "/plots --python /nonexistent/python3");
  EXPECT_EQ(python.code, 2);
  EXPECT_FALSE(std::filesystem::exists(root + "/plots"));
}

}  // namespace
}  // namespace optionher::report
