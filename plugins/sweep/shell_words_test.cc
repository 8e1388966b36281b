#include "plugins/sweep/shell_words.h"

#include <gtest/gtest.h>

namespace optionher {
namespace {

TEST(ShellWords, PlainWordsStayAsTheyAre) {
  EXPECT_EQ(ShellQuote("/tmp/sweep/MOC-HER__options=2/cell.json"), "/tmp/sweep/MOC-HER__options=2/cell.json");
  EXPECT_EQ(ShellQuote("--seed"), "--seed");
}

TEST(ShellWords, SpecialCharactersAreSingleQuoted) {
  EXPECT_EQ(ShellQuote(""), "''");
  EXPECT_EQ(ShellQuote("a b"), "'a b'");
  EXPECT_EQ(ShellQuote("$HOME"), "'$HOME'");
  EXPECT_EQ(ShellQuote("it's"), "'it'\\''s'");
}

TEST(ShellWords, FirstWordWithAnEqualsSignIsNotAnAssignment) {
  EXPECT_EQ(ShellCommandLine({"/opt/a=b/optionher", "run", "x=y"}), "'/opt/a=b/optionher' run x=y");
  EXPECT_EQ(ShellCommandLine({"/bin/echo", "two words"}), "/bin/echo 'two words'");
}

TEST(ShellWords, JobLineAppendsToTheLogs) {
  CellJob job;
  job.command = {"/bin/optionher", "run", "/s/c/cell.json"};
  job.stdout_path = "/s/c/logs/seed_0.out";
  job.stderr_path = "/s/my c/logs/seed_0.err";
  EXPECT_EQ(JobShellLine(job), "/bin/optionher run /s/c/cell.json >>/s/c/logs/seed_0.out 2>>'/s/my c/logs/seed_0.err'");
}

}  // namespace
}  // namespace optionher
