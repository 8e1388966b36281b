// LaTeX: booktabs tables ready to \input; the caption carries the facts a reader needs, runs left
// out follow as comments.
#include <cctype>

#include <fmt/format.h>

#include "analysis/report/format_common.h"
#include "analysis/report/formats.h"

namespace optionher::report {

namespace {

std::string Escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '_': case '&': case '%': case '$': case '#': case '{': case '}':
        out += std::string("\\") + c;
        break;
      case '~': out += "\\textasciitilde{}"; break;
      case '^': out += "\\textasciicircum{}"; break;
      case '\\': out += "\\textbackslash{}"; break;
      default: out += c;
    }
  }
  // The notes mark partial rows with a dagger, which pdflatex needs spelled out.
  const std::string dagger = "†";
  for (size_t at = out.find(dagger); at != std::string::npos; at = out.find(dagger, at)) {
    out.replace(at, dagger.size(), "$^\\dagger$");
  }
  return out;
}

std::string Options(const std::optional<long long>& options) { return options ? std::to_string(*options) : "--"; }

std::string TableLine(const std::vector<std::string>& cells) {
  std::string line;
  for (size_t i = 0; i < cells.size(); ++i) line += (i ? " & " : "") + cells[i];
  return line + " \\\\\n";
}

std::string Table(const std::string& caption, const std::string& label, const std::vector<std::string>& header,
                  const std::vector<std::vector<std::string>>& rows) {
  std::string out = "\\begin{table}[ht]\n\\centering\n\\small\n";
  out += "\\caption{" + caption + "}\n\\label{" + label + "}\n";
  out += "\\begin{tabular}{ll" + std::string(header.size() - 2, 'c') + "}\n\\toprule\n" + TableLine(header) + "\\midrule\n";
  for (const auto& row : rows) out += TableLine(row);
  return out + "\\bottomrule\n\\end{tabular}\n\\end{table}\n";
}

std::string Dagger(const Report& report, const Row& row) {
  return IsPartial(report, row) ? "$^\\dagger$" : "";
}

std::string Caption(const Report& report) {
  std::string out = Escape(TableTitle(report)) + ". ";
  for (auto [label, text] : CaptionFacts(report)) {
    label[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(label[0])));  // after a full stop
    out += Escape(label) + ": " + Escape(text) + ". ";
  }
  for (const std::string& note : report.notes) out += Escape(note) + " ";
  return out.substr(0, out.size() - 1);
}

}  // namespace

std::string RenderLatex(const Report& report) {
  std::string out = "% optionher report; the tables need \\usepackage{booktabs}.\n";
  std::vector<std::string> header = {"Algorithm", "Options"};
  for (const std::string& task : report.tasks) header.push_back(Escape(task));
  header.push_back("Mean");
  std::vector<std::vector<std::string>> success, intervals;
  for (const auto& row : report.rows) {
    std::vector<std::string> a = {Escape(row.key.Label()), Options(row.key.options)};
    std::vector<std::string> b = a;
    for (const std::string& task : report.tasks) {
      if (!row.cells.count(task)) {
        a.push_back("--");
        b.push_back("--");
        continue;
      }
      const SeedStats& s = row.cells.at(task).stats;
      a.push_back(fmt::format("{} ({})\\textsuperscript{{{}}}", Fixed(s.mean), Fixed(s.std), s.n));
      b.push_back(fmt::format("{} [{}, {}]", Fixed(s.mean), Fixed(s.ci.low), Fixed(s.ci.high)));
    }
    a.push_back(fmt::format("{} ({})\\textsuperscript{{{}}}{}", Fixed(row.mean.mean), Fixed(row.mean.std), row.mean.n,
                            Dagger(report, row)));
    b.push_back(fmt::format("{} [{}, {}]{}", Fixed(row.mean.mean), Fixed(row.mean.ci.low), Fixed(row.mean.ci.high),
                            Dagger(report, row)));
    b.push_back(fmt::format("{} [{}, {}]{}", Fixed(row.iqm), Fixed(row.iqm_ci.low), Fixed(row.iqm_ci.high),
                            Dagger(report, row)));
    success.push_back(a);
    intervals.push_back(b);
  }
  out += Table(Caption(report) + " Superscripts: seeds per cell (runs, in the Mean column).", "tab:optionher-success",
               header, success);
  header.push_back("IQM");
  out += "\n" + Table(fmt::format("{} with {:g}\\,\\% stratified-bootstrap confidence intervals ({} reps, seed {}); "
                                  "IQM: interquartile mean over the row's tasks.",
                                  Escape(TableTitle(report)), kConfidencePercent, report.settings.bootstrap_reps,
                                  report.settings.seed),
                      "tab:optionher-intervals", header, intervals);
  if (!report.comparisons.empty()) {
    std::vector<std::vector<std::string>> rows;
    for (const Comparison& c : report.comparisons) {
      rows.push_back({Escape(c.x), Escape(c.y), Options(c.options), Escape(JoinTasks(c.tasks, ", ")),
                      Fixed(c.probability), fmt::format("[{}, {}]", Fixed(c.ci.low), Fixed(c.ci.high))});
    }
    out += "\n" + Table(fmt::format("Probability of improvement $P(X > Y)$ of the final {}: Mann--Whitney $U / (n_X "
                                    "n_Y)$, ties count $1/2$, averaged over the tasks both have; {:g}\\,\\% "
                                    "stratified-bootstrap interval ({} reps, seed {}).",
                                    Escape(report.settings.metric), kConfidencePercent,
                                    report.settings.bootstrap_reps, report.settings.seed),
                        "tab:optionher-improvement", {"$X$", "$Y$", "Options", "Tasks", "$P(X > Y)$", "CI"}, rows);
  }
  if (!report.usage.empty()) {
    std::vector<std::string> usage_header = {"Algorithm", "Options", "Task", "$n$"};
    for (size_t o = 0; o < report.max_options; ++o) usage_header.push_back("$o_{" + std::to_string(o) + "}$");
    std::vector<std::vector<std::string>> rows;
    for (const UsageRow& row : report.usage) {
      std::vector<std::string> cells = {Escape(row.key.Label()), Options(row.key.options), Escape(row.task),
                                        std::to_string(row.n)};
      for (size_t o = 0; o < report.max_options; ++o) {
        cells.push_back(o < row.mean.size() ? fmt::format("{} ({})", Fixed(row.mean[o]), Fixed(row.std[o])) : "--");
      }
      rows.push_back(cells);
    }
    out += "\n" + Table(fmt::format("Final share of steps each option ran (mean of the last {} logged shares), mean "
                                    "(std) over $n$ seeds.",
                                    report.settings.window),
                        "tab:optionher-option-usage", usage_header, rows);
  }
  for (const std::string& path : report.incomplete_included) out += "% incomplete run included: " + path + "\n";
  for (const LeftOutRun& run : report.left_out) out += "% left out: " + run.path + ": " + run.reason + "\n";
  return out;
}

}  // namespace optionher::report
