#include "analysis/report/formats.h"

#include <filesystem>

#include "core/errors.h"
#include "core/suggest.h"

namespace optionher::report {

Format ParseFormat(const std::string& name) {
  if (name == "md") return Format::kMarkdown;
  if (name == "csv") return Format::kCsv;
  if (name == "latex") return Format::kLatex;
  if (name == "json") return Format::kJson;
  const std::vector<std::string> known = {"md", "csv", "latex", "json"};
  throw UserError("--format: unknown format '" + name + "'." + DidYouMean(name, known) + " Formats: " +
                  JoinNames(known) + ".");
}

Format FormatForPath(const std::string& path) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext == ".csv") return Format::kCsv;
  if (ext == ".tex") return Format::kLatex;
  if (ext == ".json") return Format::kJson;
  return Format::kMarkdown;
}

std::string Render(const Report& report, Format format) {
  switch (format) {
    case Format::kMarkdown: return RenderMarkdown(report);
    case Format::kCsv: return RenderCsv(report);
    case Format::kLatex: return RenderLatex(report);
    case Format::kJson: return RenderJson(report);
  }
  return RenderMarkdown(report);
}

}  // namespace optionher::report
