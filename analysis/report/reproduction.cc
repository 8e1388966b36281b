#include "analysis/report/reproduction.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

#include <fmt/format.h>

#include "analysis/report/diagnostics.h"
#include "analysis/report/early_fork_table.h"
#include "analysis/report/env_step_table.h"
#include "analysis/report/format_common.h"
#include "analysis/report/labels.h"
#include "analysis/report/unrecorded_value.h"
#include "analysis/report/smoothing.h"
#include "core/atomic_file.h"
#include "core/errors.h"
#include "core/manifest.h"

namespace optionher::report {

namespace fs = std::filesystem;

namespace {

constexpr double kBandWithoutStd = 0.05;

std::string ValueText(const Json& v) { return v.is_string() ? v.get<std::string>() : v.dump(); }

// The runs (finished and diverged) of one (task, row).
std::vector<const SelectedRun*> RunsOf(const RunSelection& selection, const std::string& task, const RowKey& row) {
  std::vector<const SelectedRun*> out;
  for (const auto* runs : {&selection.runs, &selection.diverged}) {
    for (const SelectedRun& run : *runs) {
      if (run.task == task && run.row == row) out.push_back(&run);
    }
  }
  return out;
}

// Distinct values of one text per run, joined ("–" when none).
std::string Distinct(const std::vector<std::string>& values) {
  std::set<std::string> seen(values.begin(), values.end());
  std::string out;
  for (const std::string& v : seen) out += (out.empty() ? "" : ", ") + v;
  return out.empty() ? "–" : out;
}

std::string CodeVersion(const std::string& root, const SelectedRun& run) {
  const fs::path path = fs::path(root) / run.info.path / "provenance.json";
  if (!fs::is_regular_file(path)) return "unknown";
  const Json p = ParseJsonText(ReadFile(path.string()), path.string());
  return p.is_object() && p.contains("code_version") ? ValueText(p["code_version"]) : "unknown";
}

double WallTime(const std::string& root, const SelectedRun& run) {
  return RunWallSeconds((fs::path(root) / run.info.path / "metrics.jsonl").string());
}

std::string Minutes(double seconds) { return fmt::format("{:.1f} min", seconds / 60.0); }

// Each run's own final value, by seed ("s0 0.53, s1 0.09, s2 0.41 (diverged)", a resumed run with
// its change): seeds of one cell can end far apart, and a mean (std) of three hides which ones did.
std::string PerSeedText(const std::vector<const SelectedRun*>& runs, int window) {
  std::vector<const SelectedRun*> by_seed = runs;
  std::stable_sort(by_seed.begin(), by_seed.end(),
                   [](const SelectedRun* a, const SelectedRun* b) { return a->info.seed < b->info.seed; });
  std::string text;
  for (const SelectedRun* run : by_seed) {
    const std::vector<double>& values = run->metrics.metric.values;
    std::string value = values.empty() ? "–" : Fixed(FinalValue(values, window));
    if (run->info.diverged) {
      value += " (diverged)";
    } else if (!run->info.complete && !run->metrics.metric.iterations.empty()) {
      value += fmt::format(" (unfinished, at iteration {})", run->metrics.metric.iterations.back());
    }
    for (const std::string& change : run->info.resumed_with) value += " (resumed with " + change + ")";
    text += fmt::format("{}s{} {}", text.empty() ? "" : ", ", run->info.seed, value);
  }
  return text.empty() ? "–" : text;
}

// The paper manifest's sweep cell for (algorithm, options), resolved and flattened as the run's
// manifest is; nullopt (with `why`) when the manifest or the cell is not there.
struct PaperConfig {
  std::string cell_id;
  std::map<std::string, Json> config;
};

std::optional<PaperConfig> FindPaperConfig(const std::string& manifest_path, const std::string& algorithm,
                                           long long options, std::string* why) {
  if (!fs::is_regular_file(manifest_path)) {
    *why = "manifest not found";
    return std::nullopt;
  }
  try {
    for (const SweepCell& cell : ExpandSweep(LoadJsonFile(manifest_path))) {
      if (AlgorithmLabel(cell.raw) != algorithm || OptionsCount(cell.raw) != std::optional<long long>(options)) continue;
      Json resolved = ResolveManifest(cell.raw).ToJson();
      resolved.erase("sweep");
      return PaperConfig{cell.id, ComparableConfig(resolved)};
    }
  } catch (const UserError& e) {
    *why = e.what();
    return std::nullopt;
  }
  *why = "no sweep cell for this algorithm and option count";
  return std::nullopt;
}

std::string RelativeTo(const std::string& target, const std::string& from_file) {
  const fs::path base = fs::absolute(fs::path(from_file)).parent_path();
  return fs::relative(fs::absolute(target), base).generic_string();
}

std::string PaperText(const PaperCell& c) {
  return c.std ? fmt::format("{} ({})", Fixed(c.mean), Fixed(*c.std)) : Fixed(c.mean);
}

}  // namespace

// Paths that change no number are left out: how often to log and checkpoint, and where the MuJoCo
// model files were read from.
std::vector<std::string> SetLines(const std::map<std::string, Json>& paper, const std::map<std::string, Json>& run) {
  static const std::set<std::string> bookkeeping = {"run.checkpoint_every", "run.log_every", "env.model_dir"};
  std::vector<std::string> out;
  for (const auto& [path, value] : run) {
    if (bookkeeping.count(path)) continue;
    const auto it = paper.find(path);
    if (it == paper.end() || it->second != value) out.push_back(fmt::format("--set {}={}", path, ValueText(value)));
  }
  // A parameter of a plugin block the run has, missing from its manifest, did not exist when the
  // run was made: the run ran with what its plugin says such runs used, which needs a --set only
  // where that is not the paper manifest's value.
  const auto block_in_run = [&](const std::string& path) {
    const std::string block = path.substr(0, path.rfind('.') + 1);
    const auto it = run.lower_bound(block);
    return !block.empty() && it != run.end() && it->first.compare(0, block.size(), block) == 0;
  };
  for (const auto& [path, value] : paper) {
    if (bookkeeping.count(path) || run.count(path)) continue;
    if (!block_in_run(path)) {
      out.push_back(fmt::format("--set {}=null", path));
    } else if (const auto ran_with = UnrecordedValue(run, path); ran_with && *ran_with != value) {
      out.push_back(fmt::format("--set {}={}", path, ValueText(*ran_with)));
    }
  }
  return out;
}


PaperTable LoadPaperTable(const std::string& path) {
  const Json doc = ParseJsonText(ReadFile(path), path);
  const auto bad = [&](const std::string& what) { return UserError(path + ": " + what); };
  if (!doc.is_object() || !doc.contains("cells") || !doc["cells"].is_array()) throw bad("expected {\"cells\": [...]}");
  PaperTable table;
  table.source = doc.value("source", "");
  table.metric = doc.value("metric", table.metric);
  table.window = doc.value("window", table.window);
  if (doc.contains("manifests") && doc["manifests"].is_object()) {
    for (const auto& [task, manifest] : doc["manifests"].items()) table.manifests[task] = ValueText(manifest);
  }
  for (size_t i = 0; i < doc["cells"].size(); ++i) {
    const Json& c = doc["cells"][i];
    if (!c.is_object() || !c.contains("task") || !c["task"].is_string() || !c.contains("algorithm") ||
        !c["algorithm"].is_string() || !c.contains("options") || !c["options"].is_number_integer() ||
        !c.contains("mean") || !c["mean"].is_number() || (c.contains("std") && !c["std"].is_number())) {
      throw bad(fmt::format("cells[{}] needs task, algorithm, integer options, numeric mean and optional std", i));
    }
    PaperCell cell{c["task"], c["algorithm"], c["options"], c["mean"], std::nullopt};
    if (c.contains("std")) cell.std = c["std"].get<double>();
    table.cells.push_back(cell);
  }
  return table;
}

bool WithinPaperBand(const PaperCell& paper, double ours) {
  return std::abs(ours - paper.mean) <= 2.0 * paper.std.value_or(kBandWithoutStd) + 1e-12;
}

std::string RenderReproduction(const std::string& root, const RunSelection& selection, const Report& report,
                               const PaperTable& paper, const ReproductionSettings& settings) {
  std::string out = "# Reproduction status\n\n";
  out += fmt::format(
      "Generated from the run folders by\n\n```\n{}\n```\n\nDo not edit by hand: every number below is read from "
      "the runs (`manifest.json`, `metrics.jsonl`, `summary.json`, `provenance.json`); rerun the command after new "
      "runs.\n\n",
      settings.command);
  out += fmt::format(
      "**Paper**: {}\n\n**Ours**: the final value of `{}` (mean of a run's last {} logged iterations), mean (std) over "
      "the runs that did not diverge; n counts every run of the cell, diverged ones included. **Within** is yes when "
      "|ours − paper| ≤ 2 × the paper's std ({} where the paper prints none). **Settings** are the `--set` lines that "
      "turn the named cell of the paper manifest into what ran (a parameter added after a run was made is not listed). **Wall** is the mean wall time of one run.\n\n",
      paper.source, report.settings.metric, report.settings.window, Fixed(kBandWithoutStd));

  std::string table =
      "| task | algorithm | options | paper | ours | n | diverged | within | per seed | engine | commit | manifest (cell) "
      "| settings | wall | diagnostics |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  int cells_run = 0, cells_within = 0;
  for (const PaperCell& cell : paper.cells) {
    std::vector<const Row*> rows;
    for (const Row& row : report.rows) {
      if (row.key.algorithm == cell.algorithm && row.key.options == std::optional<long long>(cell.options)) {
        rows.push_back(&row);
      }
    }
    // Cells whose every run diverged have no row; find their keys among the diverged runs.
    std::vector<RowKey> diverged_only;
    for (const SelectedRun& run : selection.diverged) {
      if (run.task != cell.task || run.row.algorithm != cell.algorithm ||
          run.row.options != std::optional<long long>(cell.options)) {
        continue;
      }
      bool has_row = false;
      for (const Row* row : rows) has_row = has_row || (row->key == run.row && row->cells.count(cell.task));
      bool listed = false;
      for (const RowKey& k : diverged_only) listed = listed || k == run.row;
      if (!has_row && !listed) diverged_only.push_back(run.row);
    }
    std::vector<RowKey> keys;
    for (const Row* row : rows) {
      if (row->cells.count(cell.task)) keys.push_back(row->key);
    }
    keys.insert(keys.end(), diverged_only.begin(), diverged_only.end());
    const std::string lead = fmt::format("| {} | {} | {} | {} ", cell.task, cell.algorithm, cell.options, PaperText(cell));
    if (keys.empty()) {
      table += lead + "| not run | 0 | – | – | – | – | – | – | – | – | – |\n";
      continue;
    }
    ++cells_run;
    bool any_within = false;
    for (const RowKey& key : keys) {
      const Cell* stats = nullptr;
      for (const Row* row : rows) {
        if (row->key == key && row->cells.count(cell.task)) stats = &row->cells.at(cell.task);
      }
      const std::vector<const SelectedRun*> runs = RunsOf(selection, cell.task, key);
      int diverged = 0;
      std::vector<std::string> engines, commits;
      double wall = 0.0;
      for (const SelectedRun* run : runs) {
        diverged += run->info.diverged ? 1 : 0;
        engines.push_back(RunEngine(*run));
        commits.push_back(CodeVersion(root, *run));
        wall += WallTime(root, *run);
      }
      std::string ours = "all diverged", within = "no";
      if (stats != nullptr && stats->stats.n > 0) {
        ours = fmt::format("{} ({})", Fixed(stats->stats.mean), Fixed(stats->stats.std));
        const bool ok = WithinPaperBand(cell, stats->stats.mean);
        within = ok ? "yes" : "no";
        any_within = any_within || ok;
      }
      std::string manifest = "–", sets = "–";
      const auto manifest_it = paper.manifests.find(cell.task);
      if (manifest_it != paper.manifests.end() && !runs.empty()) {
        std::string why;
        const auto found = FindPaperConfig((fs::path(settings.source_dir) / manifest_it->second).string(),
                                           cell.algorithm, cell.options, &why);
        manifest = "`" + manifest_it->second + "`" + (found ? " (" + found->cell_id + ")" : " (" + why + ")");
        if (found) {
          const std::vector<std::string> lines = SetLines(found->config, runs.front()->info.config);
          sets.clear();
          for (const std::string& line : lines) sets += (sets.empty() ? "" : "<br>") + ("`" + line + "`");
          if (sets.empty()) sets = "none";
        }
      }
      std::string diagnostics = "–";
      if (!settings.plots.empty()) {
        const std::string png = (fs::path(settings.plots) / DiagnosticsPngName(cell.task, key)).string();
        if (fs::is_regular_file(png)) {
          diagnostics = fmt::format("[png]({})", RelativeTo(png, settings.out));
        }
      }
      const std::string algorithm_text = key.variant.empty() ? "" : " [" + key.variant + "]";
      table += fmt::format("| {} | {}{} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", cell.task,
                           cell.algorithm, MarkdownCell(algorithm_text), cell.options, PaperText(cell), ours, runs.size(),
                           diverged, within, PerSeedText(runs, report.settings.window), MarkdownCell(Distinct(engines)),
                           MarkdownCell(Distinct(commits)), MarkdownCell(manifest),
                           MarkdownCell(sets), runs.empty() ? "–" : Minutes(wall / static_cast<double>(runs.size())),
                           diagnostics);
    }
    cells_within += any_within ? 1 : 0;
  }
  out += fmt::format("{} of the paper's {} cells have runs; {} of those are within the paper's band.\n\n", cells_run,
                     paper.cells.size(), cells_within);
  out += table;
  out += RenderEnvStepTable(root, selection, report.settings.metric, report.settings.window);
  out += RenderEarlyForkTable(root, selection, report.settings.metric, report.settings.window);

  if (!settings.plots.empty()) {
    std::set<std::string> tasks;
    for (const PaperCell& cell : paper.cells) tasks.insert(cell.task);
    std::string curves;
    for (const std::string& task : report.tasks) {
      const std::string png = (fs::path(settings.plots) / ("success_" + task + ".png")).string();
      if (!tasks.count(task) || !fs::is_regular_file(png)) continue;
      curves += fmt::format("### {}\n\n![{} success curves]({})\n\n", task, task, RelativeTo(png, settings.out));
    }
    if (!curves.empty()) out += "\n## Curves (mean ± std over seeds)\n\n" + curves;
  }
  if (!report.left_out.empty()) {
    out += "\n## Runs left out\n\n";
    for (const LeftOutRun& run : report.left_out) out += fmt::format("- `{}`: {}\n", run.path, run.reason);
  }
  return out;
}

}  // namespace optionher::report
