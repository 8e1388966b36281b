// The end of a sweep, read from the run folders (never from a scheduler): which cells finished,
// and for every one that did not, where it is and the tail of its stderr.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "core/executor.h"

namespace optionher {

// The jobs whose run folder is not finished: no DONE marker that matches its summary and
// metrics (a diverged run is finished).
std::vector<CellJob> UnfinishedJobs(const std::vector<CellJob>& jobs);

// Of `jobs`, those whose run diverged (summary.json status "diverged").
std::vector<CellJob> DivergedJobs(const std::vector<CellJob>& jobs);

// One line per configuration with a diverged run: "  <cell>: n = 5, 2 diverged (seeds 1, 3)".
std::string DivergedReport(const std::vector<CellJob>& all, const std::vector<CellJob>& diverged);

// The last `count` lines of a text file ("" when it is missing or empty).
std::string TailLines(const std::string& path, int count);

// One block per unfinished job: cell, seed, run folder, how its process ended as the sweep saw it
// (`endings`, by run folder; kept even when the job's log could not be written) and the last
// `tail` lines of its stderr.
std::string UnfinishedReport(const std::vector<CellJob>& unfinished, const std::map<std::string, std::string>& endings,
                             int tail);

}  // namespace optionher
