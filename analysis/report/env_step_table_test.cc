#include "analysis/report/env_step_table.h"

#include <string>

#include <gtest/gtest.h>

#include "core/atomic_file.h"
#include "tests/core/test_dir.h"

namespace optionher::report {
namespace {

TEST(ValuesAtMarks, WindowMeanUpToEachMarkAndNothingPastTheRunsEnd) {
  const std::string path = optionher::testing::FreshTestDir() + "/metrics.jsonl";
  std::string text;
  for (int i = 0; i < 6; ++i) {
    text += "{\"iteration\": " + std::to_string(i) + ", \"env_steps\": " + std::to_string(100 * (i + 1)) +
            ", \"success_paper\": " + std::to_string(0.1 * i) + "}\n";
  }
  text += "{\"iteration\": 6, \"env_steps\": 700}\n";  // a line without the metric still counts as reached
  WriteFileAtomic(path, text);
  const auto v = ValuesAtMarks(path, "success_paper", 2, {50, 300, 650, 700, 701});
  EXPECT_FALSE(v[0].reached);  // before the first logged value
  ASSERT_TRUE(v[1].reached);
  EXPECT_DOUBLE_EQ(v[1].value, (0.1 + 0.2) / 2);  // iterations 1 and 2 (300 steps)
  ASSERT_TRUE(v[2].reached);
  EXPECT_DOUBLE_EQ(v[2].value, (0.4 + 0.5) / 2);
  EXPECT_TRUE(v[3].reached);
  EXPECT_FALSE(v[4].reached);
}

}  // namespace
}  // namespace optionher::report
