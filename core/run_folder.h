// What a run folder (core/runner.h) records about itself, so that nothing in it is trusted
// without being checked:
//
//   checkpoints/iter_N/run.json   which run the checkpoint belongs to: seed, a hash of the resolved
//                                 manifest, its iteration, and the length and hash of metrics.jsonl
//                                 when it was written
//   DONE                          the status and the hashes of summary.json and metrics.jsonl that
//                                 the finished run wrote
//
// `--resume` refuses a checkpoint of another seed or manifest and a metrics file whose checkpointed
// prefix is not what the run wrote; a DONE that does not match its summary and metrics is refused.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/json_text.h"

namespace optionher {

// 64-bit FNV-1a of bytes, streamed: detects edits, truncations and swapped lines (not an
// adversary, who could rewrite the records too).
class ContentHash {
 public:
  void Update(std::string_view bytes);
  std::string Hex() const;  // 16 hex digits

 private:
  uint64_t state_ = 1469598103934665603ull;
};
std::string HashOf(std::string_view bytes);

// The parts of a resolved run manifest that decide its numbers: run.output, run.log_every and
// run.checkpoint_every are left out. Throws UserError when `manifest` is not a manifest object.
Json ComparableManifest(Json manifest);
std::string ManifestHash(const Json& run_manifest);

// First JSON path where two resolved manifests differ in a setting that changes results ("" when
// none; the description is not compared). A results folder whose recorded manifest differs is
// refused (run folders, sweep folders).
std::string ManifestDifference(const Json& recorded, const Json& wanted);
// Every JSON path where they differ, in order.
std::vector<std::string> ManifestDifferences(const Json& recorded, const Json& wanted);

struct CheckpointRecord {
  long long seed = 0;
  std::string manifest_hash;
  long long iteration = 0;      // iterations done when it was written
  long long metrics_lines = 0;  // complete lines of metrics.jsonl then (one per iteration)
  long long metrics_bytes = 0;
  std::string metrics_hash;     // of those bytes
  std::string state_hash;       // of the learner's files in the checkpoint (CheckpointStateHash)

  Json ToJson() const;
  // Throws UserError naming `path` when the record is missing a field or holds a wrong type.
  static CheckpointRecord FromJson(const Json& json, const std::string& path);
};
constexpr const char* kCheckpointRecordFile = "run.json";

// Hash of every file a learner saved into checkpoint folder `dir` (names and contents, in name
// order, the record itself left out): a flipped bit anywhere in the state shows.
std::string CheckpointStateHash(const std::string& dir);

// Checks that metrics.jsonl at `path` begins with exactly the bytes `record` describes and cuts
// it back to them (lines after a checkpoint are redone on resume). Throws UserError, changing
// nothing, when the file is shorter or its prefix differs.
void RestoreMetricsPrefix(const std::string& path, const CheckpointRecord& record);
// The bytes of metrics.jsonl at `path` that `record` describes, checked as RestoreMetricsPrefix
// does; the file is left as it is.
std::string VerifiedMetricsPrefix(const std::string& path, const CheckpointRecord& record);

// DONE: written last, naming the outcome and the files it vouches for.
void WriteDone(const std::string& run_dir, const std::string& status);

enum class RunStatus {
  kAbsent,      // no run folder, or an empty one
  kUnfinished,  // a run that can resume (or restart): no DONE
  kCompleted,   // DONE, verified, status "completed"
  kDiverged,    // DONE, verified, status "diverged": finished with that outcome
  kDamaged,     // a DONE that does not match what it vouches for, or an unreadable record
};

struct RunFolderState {
  RunStatus status = RunStatus::kAbsent;
  std::string problem;  // kDamaged: what is wrong, for a person
  Json summary;         // kCompleted and kDiverged: summary.json
};

// Never throws: reads DONE, summary.json and metrics.jsonl of `run_dir`.
RunFolderState InspectRunFolder(const std::string& run_dir);

// Removes what an interrupted writer left: "<file>.tmp.<pid>" files and ".tmp_*" checkpoint
// folders. Call only while holding the folder's lock, so no living writer owns them.
void RemoveStaleTemporaries(const std::string& run_dir);

}  // namespace optionher
