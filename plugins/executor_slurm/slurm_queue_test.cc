#include "plugins/executor_slurm/slurm_queue.h"

#include <gtest/gtest.h>

namespace optionher {
namespace {

TEST(SlurmQueue, FinalStatesAreNotActive) {
  const ArrayState s = CountStates("COMPLETED\nFAILED\nTIMEOUT\nCANCELLED\nOUT_OF_MEMORY\nNODE_FAIL\n");
  EXPECT_FALSE(s.active());
  EXPECT_FALSE(CountStates("").active());
}

TEST(SlurmQueue, RunningAndWaitingAreCounted) {
  const ArrayState s = CountStates("RUNNING\nCOMPLETING\nPENDING\nREQUEUED\nCOMPLETED\nSUSPENDED \n");
  EXPECT_TRUE(s.active());
  EXPECT_EQ(s.running, 2);
  EXPECT_EQ(s.waiting, 3);
}

}  // namespace
}  // namespace optionher
