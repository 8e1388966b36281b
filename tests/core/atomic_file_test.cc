#include "core/atomic_file.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "tests/core/test_dir.h"

namespace optionher {
namespace {

TEST(WriteFileAtomic, ReplacesWholeAndLeavesNoTemporaries) {
  const std::string dir = testing::FreshTestDir();
  const std::string path = dir + "/sub/a.json";
  WriteFileAtomic(path, "first");
  WriteFileAtomic(path, "second");
  EXPECT_EQ(ReadFile(path), "second");
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir + "/sub")) files += e.is_regular_file();
  EXPECT_EQ(files, 1);
}

TEST(LineAppender, AppendsFlushedLinesAndReaderDropsPartialLine) {
  const std::string path = testing::FreshTestDir() + "/m.jsonl";
  {
    LineAppender a(path);
    a.Append("{\"iteration\": 0}");
    a.Append("{\"iteration\": 1}");
    // Visible before the appender closes: each line is flushed.
    EXPECT_EQ(ReadCompleteLines(path).size(), 2u);
  }
  std::ofstream(path, std::ios::app) << "{\"iterat";  // an interrupted write
  const auto lines = ReadCompleteLines(path);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[1], "{\"iteration\": 1}");
}

}  // namespace
}  // namespace optionher
