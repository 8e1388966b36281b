// optionher report DIR [--format md|csv|latex|json] [--out FILE] [--plots DIR] [--metric M]
//                      [--window W] [--bootstrap-reps N] [--seed S] [--compare X:Y ...]
//                      [--include-incomplete] [--plot-script FILE] [--python EXE]
//                      [--reproduction FILE [--paper-table FILE] [--source-dir DIR]]
#include <iostream>
#include <optional>

#include <fmt/format.h>

#include "analysis/report/formats.h"
#include "analysis/report/plotting.h"
#include "analysis/report/report_model.h"
#include "analysis/report/reproduction.h"
#include "analysis/report/run_selection.h"
#include "core/atomic_file.h"
#include "core/cli/command.h"
#include "core/cli/options.h"
#include "core/errors.h"

namespace optionher::report {
namespace {

constexpr const char* kUsage =
    "optionher report DIR [--format md|csv|latex|json] [--out FILE] [--plots DIR] [--metric M] [--window W] "
    "[--bootstrap-reps N] [--seed S] [--compare X:Y ...] [--include-incomplete] [--reproduction FILE]";

std::pair<std::string, std::string> ParseComparison(const std::string& text) {
  const size_t colon = text.find(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == text.size()) {
    throw UserError("--compare: expected X:Y with two row labels, e.g. MOC-2HER:MOC-HER, got '" + text + "'");
  }
  return {text.substr(0, colon), text.substr(colon + 1)};
}

int RunReport(const std::vector<std::string>& args) {
  std::string dir, format_name, out, plots, python, reproduction;
  std::string paper_table = DefaultPaperTable(), source_dir = DefaultSourceDir();
  std::string plot_script = DefaultPlotScript();
  std::vector<std::string> compare;
  long long seed = 0;
  ReportSettings settings;
  po::options_description options("options");
  options.add_options()("dir", po::value(&dir)->required(), "results tree (searched recursively for run folders)")(
      "format", po::value(&format_name), "md, csv, latex or json (default: from --out's extension, else md)")(
      "out", po::value(&out), "write the report to FILE (atomically) instead of stdout")(
      "plots", po::value(&plots), "also write learning and option-usage curves (PNG) and their data into DIR")(
      "metric", po::value(&settings.metric)->default_value(settings.metric), "metrics.jsonl key to report")(
      "window", po::value(&settings.window)->default_value(settings.window),
      "smoothing window: the final value is the mean of the last W logged values")(
      "bootstrap-reps", po::value(&settings.bootstrap_reps)->default_value(settings.bootstrap_reps),
      "bootstrap replicates per interval")(
      "seed", po::value(&seed)->default_value(0), "bootstrap seed (intervals are reproducible from seed and reps)")(
      "compare", po::value(&compare)->composing(),
      "X:Y row labels for P(X > Y), repeatable (default: MOC-2HER:MOC-HER and MOC:IOC)")(
      "include-incomplete", po::bool_switch(&settings.include_incomplete),
      "also use runs without DONE (up to their last logged iteration)")(
      "plot-script", po::value(&plot_script)->default_value(plot_script), "the script that draws the PNGs")(
      "python", po::value(&python), "Python interpreter with matplotlib (default: python3, then /usr/bin/python3)")(
      "reproduction", po::value(&reproduction),
      "write the paper-vs-ours Markdown (docs/REPRODUCTION.md) to FILE instead of the report; with --plots it embeds "
      "the curves")(
      "paper-table", po::value(&paper_table)->default_value(paper_table), "the paper's values (JSON)")(
      "source-dir", po::value(&source_dir)->default_value(source_dir),
      "the source tree whose paper manifests the --set lines are relative to");
  po::positional_options_description positional;
  positional.add("dir", 1);
  po::variables_map vm;
  if (!ParseCommandLine(args, kUsage, options, vm, &positional)) return 0;

  if (settings.window < 1) throw UserError("--window must be at least 1");
  if (settings.bootstrap_reps < 1) throw UserError("--bootstrap-reps must be at least 1");
  if (seed < 0) throw UserError("--seed must be 0 or more");
  settings.seed = static_cast<uint64_t>(seed);
  for (const std::string& pair : compare) settings.comparisons.push_back(ParseComparison(pair));
  const Format format = vm.count("format") ? ParseFormat(format_name) : FormatForPath(out);
  // Fail on a missing interpreter before any work is done.
  if (!plots.empty()) python = FindPlottingPython(python);

  const std::optional<PaperTable> paper =
      reproduction.empty() ? std::nullopt : std::optional<PaperTable>(LoadPaperTable(paper_table));
  const RunSelection selection = SelectRuns(dir, settings.metric, settings.include_incomplete);
  const Report report = BuildReport(selection, settings);
  if (paper) {
    if (!plots.empty()) {
      const auto pngs =
          WritePlots(selection, PlotSettings{plots, dir, settings.metric, settings.window, plot_script, python});
      std::cerr << fmt::format("wrote {} plot(s) into {}\n", pngs.size(), plots);
    }
    std::string command = "optionher report";
    for (const std::string& arg : args) command += " " + arg;
    WriteFileAtomic(reproduction, RenderReproduction(dir, selection, report, *paper,
                                                     ReproductionSettings{reproduction, plots, command, source_dir}));
    std::cerr << "wrote " << reproduction << "\n";
    return 0;
  }
  const std::string text = Render(report, format);
  if (out.empty()) {
    std::cout << text;
  } else {
    WriteFileAtomic(out, text);
    std::cerr << "wrote " << out << "\n";
  }
  if (!report.left_out.empty()) {
    std::cerr << fmt::format("note: {} run(s) left out (listed in the report)\n", report.left_out.size());
  }
  if (!plots.empty()) {
    const auto pngs = WritePlots(selection, PlotSettings{plots, dir, settings.metric, settings.window, plot_script, python});
    std::cerr << fmt::format("wrote {} plot(s) and the CSV files they draw into {}\n", pngs.size(),
                             plots);
  }
  return 0;
}

}  // namespace

OPTIONHER_REGISTER_COMMAND("report", "tables, statistics and plots from a results tree", RunReport);

}  // namespace optionher::report
