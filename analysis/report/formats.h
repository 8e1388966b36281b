// Rendering a Report: Markdown (the default, for reading), CSV (long format, for analysis),
// LaTeX (booktabs tables for a paper) and JSON (everything, for machines). Every format carries
// the caption facts: metric, window, seeds per cell, bootstrap reps and seed, runs left out.
#pragma once

#include <string>

#include "analysis/report/report_model.h"

namespace optionher::report {

enum class Format { kMarkdown, kCsv, kLatex, kJson };

// "md", "csv", "latex", "json"; throws UserError otherwise.
Format ParseFormat(const std::string& name);
// The format a file name implies by its extension (.md, .csv, .tex, .json), else Markdown.
Format FormatForPath(const std::string& path);

std::string Render(const Report& report, Format format);
std::string RenderMarkdown(const Report& report);
std::string RenderCsv(const Report& report);
std::string RenderLatex(const Report& report);
std::string RenderJson(const Report& report);

}  // namespace optionher::report
