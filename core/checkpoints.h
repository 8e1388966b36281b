// The checkpoints of a run folder: `checkpoints/iter_N/` (the learner's files and run.json, the
// record of what the checkpoint belongs to; core/run_folder.h) and `checkpoints/LATEST`, which
// names the newest. Only the newest is kept.
#pragma once

#include <optional>
#include <string>

#include "core/algorithm.h"
#include "core/run_folder.h"

namespace optionher {

struct Checkpoint {
  std::string dir;
  CheckpointRecord record;
};

// The checkpoint LATEST names, with its record; nullopt when there is none yet. Anything other
// than a checkpoint written here by the runner — LATEST naming a folder elsewhere, a missing or
// damaged record, learner files changed since — is a UserError.
std::optional<Checkpoint> FindCheckpoint(const std::string& run_dir);

// Saves `algo` as checkpoint iter_<iterations done> with `record` (its state hash filled in),
// then points LATEST at it and removes older ones. A crash at any moment leaves LATEST naming a
// complete checkpoint (or none).
void WriteCheckpoint(const Algorithm& algo, const std::string& run_dir, CheckpointRecord record);

}  // namespace optionher
