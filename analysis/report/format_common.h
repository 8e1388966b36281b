// Wording and number formatting shared by the renderers, so every format says the same thing.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "analysis/report/report_model.h"

namespace optionher::report {

// Two decimals, as the paper's tables ("-0.00" prints as "0.00").
std::string Fixed(double value);
// Every digit needed to read the number back exactly (CSV and JSON).
std::string Exact(double value);

// "Final success rate" for success metrics, else "Final <metric>".
std::string TableTitle(const Report& report);

// The caption facts as (label, sentence) pairs, in reading order.
std::vector<std::pair<std::string, std::string>> CaptionFacts(const Report& report);

// Whether a row's Mean and IQM cover fewer tasks than the table has (marked with †).
bool IsPartial(const Report& report, const Row& row);

// A Markdown table cell: '|' escaped.
std::string MarkdownCell(const std::string& text);

// A CSV field, quoted when it holds a comma, a quote or a newline (RFC 4180).
std::string CsvField(const std::string& text);

std::string JoinTasks(const std::vector<std::string>& tasks, const std::string& separator);

}  // namespace optionher::report
