#include "core/run_folder.h"

#include <algorithm>
#include <filesystem>
#include <regex>

#include <fmt/format.h>

#include "core/atomic_file.h"
#include "core/errors.h"

namespace optionher {

namespace fs = std::filesystem;

void ContentHash::Update(std::string_view bytes) {
  for (const char c : bytes) {
    state_ ^= static_cast<unsigned char>(c);
    state_ *= 1099511628211ull;
  }
}

std::string ContentHash::Hex() const { return fmt::format("{:016x}", state_); }

std::string HashOf(std::string_view bytes) {
  ContentHash h;
  h.Update(bytes);
  return h.Hex();
}

Json ComparableManifest(Json manifest) {
  if (!manifest.is_object() || !manifest.contains("run") || !manifest["run"].is_object()) {
    throw UserError("not a resolved manifest (expected an object with a \"run\" object)");
  }
  manifest["run"].erase("output");
  manifest["run"].erase("log_every");
  manifest["run"].erase("checkpoint_every");
  return manifest;
}

std::string ManifestHash(const Json& run_manifest) { return HashOf(ComparableManifest(run_manifest).dump()); }

namespace {

void CollectDifferences(const Json& a, const Json& b, const std::string& path, std::vector<std::string>* out) {
  const std::string here = path.empty() ? "(root)" : path;
  if (a.is_number() && b.is_number()) {  // 3 (unsigned) equals 3 (signed)
    if (a != b) out->push_back(here);
    return;
  }
  if (a.type() != b.type()) {
    out->push_back(here);
    return;
  }
  if (a.is_object()) {
    for (const auto& [k, v] : a.items()) {
      const std::string p = path.empty() ? k : path + "." + k;
      if (!b.contains(k)) {
        out->push_back(p);
      } else {
        CollectDifferences(v, b[k], p, out);
      }
    }
    for (const auto& [k, v] : b.items()) {
      if (!a.contains(k)) out->push_back(path.empty() ? k : path + "." + k);
    }
  } else if (a.is_array()) {
    if (a.size() != b.size()) {
      out->push_back(here);
      return;
    }
    for (size_t i = 0; i < a.size(); ++i) CollectDifferences(a[i], b[i], fmt::format("{}[{}]", path, i), out);
  } else if (a != b) {
    out->push_back(here);
  }
}

}  // namespace

std::vector<std::string> ManifestDifferences(const Json& recorded, const Json& wanted) {
  // The description is prose about the experiment: rewording it changes no number.
  Json a = ComparableManifest(recorded), b = ComparableManifest(wanted);
  a.erase("description");
  b.erase("description");
  std::vector<std::string> out;
  CollectDifferences(a, b, "", &out);
  return out;
}

std::string ManifestDifference(const Json& recorded, const Json& wanted) {
  const auto all = ManifestDifferences(recorded, wanted);
  return all.empty() ? "" : all.front();
}

Json CheckpointRecord::ToJson() const {
  return {{"seed", seed},
          {"manifest_hash", manifest_hash},
          {"iteration", iteration},
          {"metrics_lines", metrics_lines},
          {"metrics_bytes", metrics_bytes},
          {"metrics_hash", metrics_hash},
          {"state_hash", state_hash}};
}

std::string CheckpointStateHash(const std::string& dir) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (entry.is_regular_file() && entry.path().filename() != kCheckpointRecordFile) files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  ContentHash h;
  for (const fs::path& file : files) {
    const std::string name = file.lexically_relative(dir).string();
    h.Update(name);
    h.Update(std::string_view("\0", 1));
    const std::string content = ReadFile(file.string());
    h.Update(std::to_string(content.size()));
    h.Update(content);
  }
  return h.Hex();
}

CheckpointRecord CheckpointRecord::FromJson(const Json& json, const std::string& path) {
  const auto bad = [&path](const std::string& what) {
    return UserError("checkpoint record '" + path + "' is damaged (" + what +
                     "); the checkpoint cannot be trusted: delete the run folder and start again");
  };
  if (!json.is_object()) throw bad("not a JSON object");
  CheckpointRecord r;
  for (const char* key : {"seed", "iteration", "metrics_lines", "metrics_bytes"}) {
    if (!json.contains(key) || !json[key].is_number_integer() || json[key].get<long long>() < 0) {
      throw bad(std::string("'") + key + "' is not a whole number >= 0");
    }
  }
  for (const char* key : {"manifest_hash", "metrics_hash", "state_hash"}) {
    if (!json.contains(key) || !json[key].is_string()) throw bad(std::string("'") + key + "' is not a string");
  }
  r.seed = json["seed"];
  r.iteration = json["iteration"];
  r.metrics_lines = json["metrics_lines"];
  r.metrics_bytes = json["metrics_bytes"];
  r.manifest_hash = json["manifest_hash"];
  r.metrics_hash = json["metrics_hash"];
  r.state_hash = json["state_hash"];
  return r;
}

namespace {

// `path`'s whole text, checked to begin with exactly the bytes `record` describes.
std::string CheckedMetrics(const std::string& path, const CheckpointRecord& record) {
  const std::string text = FileExists(path) ? ReadFile(path) : "";
  const auto refuse = [&](const std::string& why) {
    return UserError(fmt::format("'{}' {}, so it is not what this run wrote before its checkpoint at iteration {}; "
                                 "the run cannot continue from it: restore the file, or delete the run folder and "
                                 "start again",
                                 path, why, record.iteration));
  };
  const auto bytes = static_cast<size_t>(record.metrics_bytes);
  if (text.size() < bytes) {
    throw refuse(fmt::format("holds {} bytes where the checkpoint recorded {}", text.size(), record.metrics_bytes));
  }
  const std::string_view prefix(text.data(), bytes);
  if (HashOf(prefix) != record.metrics_hash) throw refuse("was changed in its first " +
                                                          std::to_string(record.metrics_lines) + " lines");
  long long lines = 0;
  for (const char c : prefix) lines += c == '\n';
  if (lines != record.metrics_lines || (bytes > 0 && prefix.back() != '\n')) {
    throw refuse("does not end a line where the checkpoint did");
  }
  return text;
}

}  // namespace

void RestoreMetricsPrefix(const std::string& path, const CheckpointRecord& record) {
  const std::string text = CheckedMetrics(path, record);
  const auto bytes = static_cast<size_t>(record.metrics_bytes);
  if (text.size() != bytes) WriteFileAtomic(path, text.substr(0, bytes));
}

std::string VerifiedMetricsPrefix(const std::string& path, const CheckpointRecord& record) {
  return CheckedMetrics(path, record).substr(0, static_cast<size_t>(record.metrics_bytes));
}

void WriteDone(const std::string& run_dir, const std::string& status) {
  const std::string metrics = FileExists(run_dir + "/metrics.jsonl") ? ReadFile(run_dir + "/metrics.jsonl") : "";
  long long lines = 0;
  for (const char c : metrics) lines += c == '\n';
  const Json done = {{"status", status},
                     {"summary_hash", HashOf(ReadFile(run_dir + "/summary.json"))},
                     {"metrics_lines", lines},
                     {"metrics_hash", HashOf(metrics)}};
  WriteFileAtomic(run_dir + "/DONE", done.dump() + "\n");
}

namespace {

// The problem with a folder's DONE, or "" when it matches its summary and metrics.
std::string DoneProblem(const std::string& dir, Json* summary) {
  const std::string done_path = dir + "/DONE";
  if (!fs::is_regular_file(done_path)) return "DONE is not a file";
  const Json done = Json::parse(ReadFile(done_path), nullptr, false);
  if (!done.is_object() || !done.contains("summary_hash") || !done.contains("metrics_hash") ||
      !done.contains("status") || !done["status"].is_string()) {
    return "DONE was not written by a finished run (it holds no record of its summary and metrics)";
  }
  if (!fs::is_regular_file(dir + "/summary.json")) return "DONE vouches for summary.json, which is missing";
  const std::string summary_text = ReadFile(dir + "/summary.json");
  if (HashOf(summary_text) != done["summary_hash"]) return "summary.json was changed after the run finished";
  const std::string metrics = fs::is_regular_file(dir + "/metrics.jsonl") ? ReadFile(dir + "/metrics.jsonl") : "";
  if (HashOf(metrics) != done["metrics_hash"]) return "metrics.jsonl was changed after the run finished";
  *summary = Json::parse(summary_text, nullptr, false);
  if (!summary->is_object() || summary->value("status", "") != done["status"]) {
    return "summary.json does not name the status DONE records";
  }
  return "";
}

}  // namespace

RunFolderState InspectRunFolder(const std::string& run_dir) {
  RunFolderState state;
  std::error_code ec;
  if (!fs::exists(run_dir, ec) || fs::is_empty(run_dir, ec)) return state;
  if (!fs::exists(run_dir + "/DONE", ec)) {
    state.status = RunStatus::kUnfinished;
    return state;
  }
  try {
    state.problem = DoneProblem(run_dir, &state.summary);
  } catch (const std::exception& e) {
    state.problem = std::string("cannot read it: ") + e.what();
  }
  if (!state.problem.empty()) {
    state.status = RunStatus::kDamaged;
    state.summary = Json();
    return state;
  }
  state.status = state.summary["status"] == "diverged" ? RunStatus::kDiverged : RunStatus::kCompleted;
  return state;
}

void RemoveStaleTemporaries(const std::string& run_dir) {
  static const std::regex kTemporaryFile(R"(.*\.tmp\.[0-9]+)");
  for (const std::string& dir : {run_dir, run_dir + "/checkpoints"}) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) continue;
    for (const auto& entry : fs::directory_iterator(dir, ec)) {
      const std::string name = entry.path().filename().string();
      if (std::regex_match(name, kTemporaryFile) || (dir != run_dir && name.rfind(".tmp_", 0) == 0)) {
        RemoveAll(entry.path().string());
      }
    }
  }
}

}  // namespace optionher
