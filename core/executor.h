// The `executor` plugin interface: how the cells of a sweep are run (`local`: a pool of worker
// processes on this machine; `slurm`: one job array on a cluster).
//
// Everything that does not depend on where cells run is the sweep command's job, not an
// executor's: validating the manifest, laying out the folders, deciding which cells still need to
// run, and afterwards reading every cell's result from its run folder (DONE or not). An executor
// only starts the command lines it is given, each as its own process, and waits for them to end.
// Every command resumes its run from the last checkpoint, so running one again is always safe.
// See docs/SWEEPS.md.
#pragma once

#include <functional>
#include <memory>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "core/params.h"

namespace optionher {

// One (configuration, seed) cell of a sweep. Paths are absolute.
struct CellJob {
  std::string cell_id;        // the configuration's readable id, e.g. "MOC-HER__options=2"
  long long seed = 0;
  std::string manifest_path;  // the configuration's manifest: the input of `optionher run`
  std::string run_dir;        // where the run writes: <sweep>/<cell id>/seed_<seed>
  std::string stdout_path;    // the process's stdout and stderr, appended across attempts
  std::string stderr_path;
  std::vector<std::string> command;  // argv of `optionher run ... --seed S --resume`
};

struct SweepPlan {
  std::string name;           // the manifest's name
  std::string sweep_dir;      // absolute
  std::vector<CellJob> jobs;  // the cells still to run, at least one (DONE cells are never in a plan)
};

// Set in the environment of every cell that a sweep starts, by every executor: the run is one of
// the sweep's cells and works under the sweep's lock (a run started by hand into a sweep's cell
// takes that lock itself; core/runner.h).
constexpr const char* kSweepCellVariable = "OPTIONHER_SWEEP_CELL";

// Set in the environment of every cell: one thread per run (OpenMP, and with it LibTorch's
// intra-op pool, and the BLAS), since a sweep's parallelism comes from running cells side by side;
// and kSweepCellVariable.
inline const std::vector<std::pair<std::string, std::string>>& CellEnvironment() {
  static const std::vector<std::pair<std::string, std::string>> environment = {
      {"OMP_NUM_THREADS", "1"}, {"MKL_NUM_THREADS", "1"}, {"OPENBLAS_NUM_THREADS", "1"}, {kSweepCellVariable, "1"}};
  return environment;
}

class Executor {
 public:
  static constexpr const char* kKind = "executor";
  using Factory = std::function<std::unique_ptr<Executor>(const Params&)>;
  virtual ~Executor() = default;

  // Throws UserError when the plan cannot run here (no `sbatch` on PATH, a job array from an
  // earlier sweep of the same folder still queued, ...). Called before the sweep writes anything.
  virtual void CheckReady(const SweepPlan& plan) const = 0;

  // What Run would do, for `--dry-run`: writes to `out` and touches nothing else.
  virtual void Describe(const SweepPlan& plan, std::ostream& out) const = 0;

  // Runs every job of the plan to its end, successful or not. Returns false when a stop was
  // requested (SIGINT/SIGTERM, see core/runner.h) and the runs still going were told to stop at
  // their next checkpoint. `endings` gets one entry per job: how its process ended when that was
  // not a success ("exited with code 2", "could not start: ..."), "" when it succeeded or the
  // executor cannot tell. The sweep keeps these even when a job's log could not be written.
  virtual bool Run(const SweepPlan& plan, std::vector<std::string>* endings) = 0;
};

}  // namespace optionher
