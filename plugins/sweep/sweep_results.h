// The end of a sweep, read from the run folders (never from a scheduler): which cells finished,
// and for every one that did not, where it is and the tail of its stderr.
#pragma once

#include <string>
#include <vector>

#include "core/executor.h"

namespace optionher {

// The jobs whose run folder holds no DONE marker.
std::vector<CellJob> UnfinishedJobs(const std::vector<CellJob>& jobs);

// The last `count` lines of a text file ("" when it is missing or empty).
std::string TailLines(const std::string& path, int count);

// One block per unfinished job: cell, seed, run folder and the last `tail` lines of its stderr.
std::string UnfinishedReport(const std::vector<CellJob>& unfinished, int tail);

}  // namespace optionher
