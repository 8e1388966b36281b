// How a sweep maps onto folders (docs/SWEEPS.md):
//
//   DIR/sweep.json                       the sweep's resolved manifest: what DIR was made from
//   DIR/sweep.lock                       held while a sweep, or a run it started, works in DIR
//   DIR/<cell id>/cell.json              the configuration's resolved manifest (input of `run`)
//   DIR/<cell id>/seed_<s>/              the run folder of one cell (core/runner.h)
//   DIR/<cell id>/logs/seed_<s>.out|.err that run's stdout and stderr, appended across attempts
//
// A cell is one (configuration, seed) pair; configurations come from ExpandSweep.
#pragma once

#include <string>
#include <vector>

#include "core/executor.h"
#include "core/params.h"

namespace optionher {

// What a cell's run folder holds (core/run_folder.h). Done and diverged cells are finished: a
// diverged run ended with that outcome and is counted, not retried. A damaged one (a DONE that
// does not match its files) is run again, and its run refuses it, saying why.
enum class CellState { kDone, kDiverged, kResume, kStart, kDamaged };

struct SweepConfig {
  std::string id;
  Json manifest;  // resolved, with run.output = DIR/<id>
};

struct Sweep {
  std::string name;
  std::string dir;  // absolute
  Json manifest;    // what DIR/sweep.json records: the resolved manifest, sweep block included
  std::vector<SweepConfig> configs;
  std::vector<CellJob> cells;     // every configuration × its seeds, in that order
  std::vector<CellState> states;  // one per cell, from what its run folder holds
};

// Validates `raw` completely (every configuration) and lays it out in `dir` (empty: the
// manifest's run.output); each cell's command runs `binary`. Reads DIR but writes nothing. Throws
// UserError on an invalid manifest and on a DIR that holds anything but this sweep.
Sweep PlanSweep(const Json& raw, const std::string& dir, const std::string& binary);

// The executor's share of a sweep: every cell that is not finished (done or diverged).
SweepPlan PendingPlan(const Sweep& sweep);

// Writes DIR/sweep.json (kept when present), every cell.json and the log folders.
void WriteSweepFiles(const Sweep& sweep);

}  // namespace optionher
