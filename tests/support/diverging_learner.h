// Hooks of the test-only `test_diverging` learner (tests/support/diverging_learner.cc).
#pragma once

namespace optionher::testing {

// Every test_diverging learner throws std::runtime_error("simulated crash") when it starts
// iteration `iteration` (-1: never), as if the process died there: the run folder is left as a
// killed run leaves it, while its manifest stays the one to resume with.
void CrashTestLearnersAt(int iteration);

}  // namespace optionher::testing
