// `report DIR --reproduction FILE`: the paper's table next to ours, written from the run folders.
//
// For every cell of the paper's table (analysis/report/paper_results.json: task × algorithm ×
// options) it lists the paper's mean (std) and, for each configuration run in that cell, ours:
// mean (std) of the final window values over the runs that finished, n (all runs) and how many
// diverged, whether ours is within the paper's band, the engine, the commits (provenance.json),
// the paper manifest and sweep cell with the `--set` lines that turn it into what ran, and the
// mean wall time of a run. A cell with no run says "not run". With --plots it embeds the success
// curves of each task and links each cell's diagnostics figure.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "analysis/report/report_model.h"
#include "analysis/report/run_selection.h"

namespace optionher::report {

struct PaperCell {
  std::string task;       // "Reach"
  std::string algorithm;  // "MOC-HER"
  long long options = 0;
  double mean = 0.0;
  std::optional<double> std;  // the paper prints some cells without one
};

struct PaperTable {
  std::string source;                            // the citation
  std::string metric = "success_paper";
  int window = 20;
  std::map<std::string, std::string> manifests;  // task -> manifest path, relative to the source tree
  std::vector<PaperCell> cells;                  // in the paper's order
};

// This build's analysis/report/paper_results.json and source tree (configured by CMake).
std::string DefaultPaperTable();
std::string DefaultSourceDir();

// Throws UserError naming the file and the entry for a malformed table.
PaperTable LoadPaperTable(const std::string& path);

// Ours is "within" the paper when |ours − paper| ≤ 2·(paper std), with 0.05 standing in for a std
// the paper does not print.
bool WithinPaperBand(const PaperCell& paper, double ours);

// The `--set` lines that turn the paper manifest's configuration into a run's (both flattened to
// "block.parameter" paths); a parameter the run predates counts as what such runs ran with.
std::vector<std::string> SetLines(const std::map<std::string, Json>& paper, const std::map<std::string, Json>& run);

struct ReproductionSettings {
  std::string out;         // the Markdown file being written
  std::string plots;       // the --plots folder, "" when none
  std::string command;     // the command that regenerates the file, printed at its top
  std::string source_dir;  // where the table's manifest paths are read
};

std::string RenderReproduction(const std::string& root, const RunSelection& selection, const Report& report,
                               const PaperTable& paper, const ReproductionSettings& settings);

}  // namespace optionher::report
