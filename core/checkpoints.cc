#include "core/checkpoints.h"

#include <filesystem>
#include <regex>

#include <fmt/format.h>

#include "core/atomic_file.h"
#include "core/errors.h"

namespace optionher {

namespace fs = std::filesystem;

std::optional<Checkpoint> FindCheckpoint(const std::string& out) {
  const std::string root = out + "/checkpoints";
  const std::string latest = root + "/LATEST";
  std::error_code ec;
  if (!fs::exists(root, ec)) return std::nullopt;
  if (!fs::is_directory(root, ec)) {
    throw UserError("'" + root + "' is not a folder; the run folder is damaged: delete it and start again");
  }
  if (!fs::exists(latest, ec)) return std::nullopt;  // killed before its first checkpoint was named
  if (!fs::is_regular_file(latest, ec)) {
    throw UserError("checkpoint index '" + latest + "' is not a file; the run folder is damaged: delete it and start "
                    "again");
  }
  std::string name = ReadFile(latest);
  while (!name.empty() && (name.back() == '\n' || name.back() == ' ')) name.pop_back();
  static const std::regex kName("iter_[0-9]{6,9}");
  if (!std::regex_match(name, kName)) {
    throw UserError("corrupt checkpoint index '" + latest + "' (it names '" + name.substr(0, 60) +
                    "', not a checkpoint of this folder); delete the run folder or restore the checkpoint");
  }
  Checkpoint c;
  c.dir = root + "/" + name;
  if (!fs::is_directory(c.dir, ec)) {
    throw UserError("corrupt checkpoint index '" + latest + "' (names '" + name +
                    "', which is missing); delete the run folder or restore the checkpoint");
  }
  const std::string record_path = c.dir + "/" + kCheckpointRecordFile;
  if (!fs::is_regular_file(record_path, ec)) {
    throw UserError("checkpoint '" + c.dir + "' records no run it belongs to (" + kCheckpointRecordFile +
                    " is missing: copied in, or written by an older version); delete the run folder and start again");
  }
  c.record = CheckpointRecord::FromJson(ParseJsonText(ReadFile(record_path), record_path), record_path);
  if (c.record.iteration != std::stoll(name.substr(5))) {
    throw UserError("checkpoint '" + c.dir + "' records iteration " + std::to_string(c.record.iteration) +
                    ", not the one its name says; delete the run folder and start again");
  }
  if (CheckpointStateHash(c.dir) != c.record.state_hash) {
    throw UserError("checkpoint '" + c.dir + "' was changed after it was written (its files do not match its record); "
                    "the run cannot continue from it: delete the run folder and start again");
  }
  return c;
}

void WriteCheckpoint(const Algorithm& algo, const std::string& out, CheckpointRecord record) {
  const std::string name = fmt::format("iter_{:06}", algo.iterations_done());
  const std::string root = out + "/checkpoints";
  const std::string tmp = root + "/.tmp_" + name;
  const std::string final_dir = root + "/" + name;
  RemoveAll(tmp);
  MakeDirs(tmp);
  algo.Save(tmp);
  record.state_hash = CheckpointStateHash(tmp);
  WriteFileAtomic(tmp + "/" + kCheckpointRecordFile, record.ToJson().dump(2) + "\n");
  RemoveAll(final_dir);
  std::error_code ec;
  fs::rename(tmp, final_dir, ec);
  if (ec) throw UserError("cannot rename checkpoint '" + tmp + "' into '" + final_dir + "': " + ec.message());
  WriteFileAtomic(root + "/LATEST", name + "\n");
  // Keep only the newest checkpoint; LATEST already points to it.
  for (const auto& entry : fs::directory_iterator(root, ec)) {
    if (entry.is_directory() && entry.path().filename() != name) RemoveAll(entry.path().string());
  }
}

}  // namespace optionher
