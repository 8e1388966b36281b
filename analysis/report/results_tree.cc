#include "analysis/report/results_tree.h"

#include <algorithm>
#include <filesystem>

#include <fmt/format.h>

#include "analysis/report/labels.h"
#include "core/atomic_file.h"
#include "core/errors.h"
#include "core/manifest.h"

namespace optionher::report {

namespace fs = std::filesystem;

namespace {

bool IsRunFolder(const fs::path& dir) {
  return fs::is_regular_file(dir / "manifest.json") && fs::is_regular_file(dir / "metrics.jsonl");
}

// A run resumed with `--set` (after a divergence, say) belongs to the configuration it started
// with; the report marks what changed and when.
void ReadResumeChanges(const fs::path& dir, RunInfo& run) {
  const fs::path path = dir / "provenance.json";
  if (!fs::is_regular_file(path)) return;
  const Json provenance = ParseJsonText(ReadFile(path.string()), path.string());
  if (!provenance.is_object() || !provenance.contains("changes")) return;
  const Json& changes = provenance["changes"];
  const auto bad = [&] {
    return UserError(path.string() + ": \"changes\" must list objects with path, from, to and iteration (as "
                     "`optionher run --resume --set` writes them)");
  };
  if (!changes.is_array()) throw bad();
  for (const Json& change : changes) {
    if (!change.is_object() || !change.contains("path") || !change["path"].is_string() || !change.contains("from") ||
        !change.contains("to") || !change.contains("iteration") || !change["iteration"].is_number_integer()) {
      throw bad();
    }
    const std::string key = change["path"];
    // A null "from": the run started before the parameter existed and did not record it, so its
    // starting configuration is what such runs ran with (the plugin's default or legacy value).
    if (change["from"].is_null()) {
      run.config.erase(key);
    } else if (run.config.count(key)) {
      run.config[key] = change["from"];
    }
    const Json& to = change["to"];
    run.resumed_with.push_back(fmt::format("{}={} from iteration {}", key, to.is_string() ? to.get<std::string>() : to.dump(),
                                           change["iteration"].get<long long>()));
  }
}

RunInfo ReadRunInfo(const fs::path& root, const fs::path& dir) {
  const std::string manifest_path = (dir / "manifest.json").string();
  const Json manifest = ParseJsonText(ReadFile(manifest_path), manifest_path);
  const auto missing = [&](const std::string& what) {
    return UserError(manifest_path + ": " + what + " (is this a run folder written by `optionher run`?)");
  };
  if (!manifest.is_object()) throw missing("expected a JSON object");
  const Json env = manifest.value("env", Json());
  if (!env.is_object() || !env.contains("name") || !env["name"].is_string()) throw missing("no env.name");
  RunInfo run;
  run.path = fs::relative(dir, root).generic_string();
  run.env = env["name"];
  const Json algorithm = manifest.value("algorithm", Json());
  if (!algorithm.is_object() || !algorithm.contains("name") || !algorithm["name"].is_string()) {
    throw missing("no algorithm.name");
  }
  run.algorithm = AlgorithmLabel(manifest);
  run.options = OptionsCount(manifest);
  const Json run_block = manifest.value("run", Json());
  if (!run_block.is_object() || !run_block.contains("seeds") || !run_block["seeds"].is_array() ||
      run_block["seeds"].size() != 1 || !run_block["seeds"][0].is_number_integer()) {
    throw missing("run.seeds must name exactly this run's seed");
  }
  run.seed = run_block["seeds"][0].get<long long>();
  run.complete = fs::exists(dir / "DONE");
  const fs::path summary_path = dir / "summary.json";
  if (fs::is_regular_file(summary_path)) {
    const Json summary = ParseJsonText(ReadFile(summary_path.string()), summary_path.string());
    run.diverged = summary.is_object() && summary.value("status", Json()) == Json("diverged");
  }
  run.config = ComparableConfig(manifest);
  ReadResumeChanges(dir, run);
  return run;
}

}  // namespace

std::vector<RunInfo> DiscoverRuns(const std::string& root) {
  std::error_code ec;
  if (!fs::is_directory(root, ec)) throw UserError("results folder '" + root + "' does not exist or is not a folder");
  std::vector<RunInfo> runs;
  const fs::path base(root);
  if (IsRunFolder(base)) {
    runs.push_back(ReadRunInfo(base, base));
    return runs;
  }
  for (auto it = fs::recursive_directory_iterator(base, ec); !ec && it != fs::recursive_directory_iterator();
       it.increment(ec)) {
    if (!it->is_directory() || !IsRunFolder(it->path())) continue;
    runs.push_back(ReadRunInfo(base, it->path()));
    it.disable_recursion_pending();  // checkpoints and the like live below a run folder
  }
  if (ec) throw UserError("cannot read results folder '" + root + "': " + ec.message());
  std::sort(runs.begin(), runs.end(), [](const RunInfo& a, const RunInfo& b) { return a.path < b.path; });
  return runs;
}

RunMetrics LoadMetrics(const std::string& root, const RunInfo& run, const std::string& metric) {
  const std::string path = (fs::path(root) / run.path / "metrics.jsonl").string();
  RunMetrics out;
  long long line_number = 0;
  for (const std::string& line : ReadCompleteLines(path)) {
    ++line_number;
    const auto bad = [&](const std::string& what) {
      return UserError(fmt::format("{}:{}: {}", path, line_number, what));
    };
    const Json record = Json::parse(line, nullptr, /*allow_exceptions=*/false);
    if (record.is_discarded() || !record.is_object()) throw bad("not a JSON object (corrupt metrics line)");
    if (!record.contains("iteration") || !record["iteration"].is_number_integer()) {
      throw bad("no integer \"iteration\"");
    }
    const long long iteration = record["iteration"];
    if (line_number == 1) {
      for (const auto& [key, value] : record.items()) {
        if (value.is_number()) out.numeric_keys.push_back(key);
      }
    }
    if (record.contains(metric) && !record[metric].is_null()) {
      if (!record[metric].is_number()) throw bad("\"" + metric + "\" is not a number");
      out.metric.iterations.push_back(iteration);
      out.metric.values.push_back(record[metric]);
    }
    if (record.contains("option_usage") && !record["option_usage"].is_null()) {
      const Json& usage = record["option_usage"];
      if (!usage.is_array() || usage.empty() ||
          !std::all_of(usage.begin(), usage.end(), [](const Json& v) { return v.is_number(); })) {
        throw bad("\"option_usage\" is not a list of numbers");
      }
      if (out.option_usage.empty()) out.option_usage.resize(usage.size());
      if (usage.size() != out.option_usage.size()) {
        throw bad(fmt::format("\"option_usage\" has {} entries, earlier lines had {}", usage.size(),
                              out.option_usage.size()));
      }
      for (size_t o = 0; o < usage.size(); ++o) {
        out.option_usage[o].iterations.push_back(iteration);
        out.option_usage[o].values.push_back(usage[o]);
      }
    }
  }
  return out;
}

}  // namespace optionher::report
