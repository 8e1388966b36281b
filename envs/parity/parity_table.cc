#include "envs/parity/parity_table.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include <fmt/format.h>

namespace optionher::parity {

Tolerance Tolerance::Relative(double fraction, double absolute_below) {
  return Tolerance(Kind::kRelative, fraction, absolute_below);
}
Tolerance Tolerance::Absolute(double bound) { return Tolerance(Kind::kAbsolute, bound, 0.0); }
Tolerance Tolerance::Distance(double bound) { return Tolerance(Kind::kDistance, bound, 0.0); }
Tolerance Tolerance::CandidateZero() { return Tolerance(Kind::kCandidateZero, 0.0, 0.0); }
Tolerance Tolerance::Info() { return Tolerance(Kind::kInfo, 0.0, 0.0); }

double Tolerance::Deviation(const std::vector<double>& reference, const std::vector<double>& candidate) const {
  if (reference.size() != candidate.size() || reference.empty()) {
    throw std::logic_error("parity: a row compares values of different sizes");
  }
  if (kind_ == Kind::kCandidateZero) {
    double largest = 0.0;
    for (double c : candidate) largest = std::max(largest, std::fabs(c));
    return largest;
  }
  double sum2 = 0.0;
  for (size_t i = 0; i < reference.size(); ++i) sum2 += (candidate[i] - reference[i]) * (candidate[i] - reference[i]);
  return std::sqrt(sum2);
}

double Tolerance::Allowed(const std::vector<double>& reference, double allowance) const {
  switch (kind_) {
    case Kind::kRelative: {
      const double r = std::fabs(reference.front());
      if (r < absolute_below_) return absolute_below_ + allowance;
      return bound_ * r + allowance;
    }
    case Kind::kAbsolute:
    case Kind::kDistance: return bound_ + allowance;
    case Kind::kCandidateZero: return 0.0;  // no sampling allowance: a single blow-up fails
    case Kind::kInfo: return INFINITY;
  }
  return 0.0;
}

std::string Tolerance::Describe(const std::string& unit) const {
  const std::string suffix = unit.empty() ? "" : " " + unit;
  switch (kind_) {
    case Kind::kRelative:
      if (absolute_below_ > 0) {
        return fmt::format("±{:g} %, ±{:g}{} below {:g}{}", 100 * bound_, absolute_below_, suffix, absolute_below_,
                           suffix);
      }
      return fmt::format("±{:g} %", 100 * bound_);
    case Kind::kAbsolute: return fmt::format("±{:g}{}", bound_, suffix);
    case Kind::kDistance: return fmt::format("≤ {:g}{} apart", bound_, suffix);
    case Kind::kCandidateZero: return "candidate = 0";
    case Kind::kInfo: return "—";
  }
  return "?";
}

nlohmann::json Tolerance::ToJson() const {
  switch (kind_) {
    case Kind::kRelative: return {{"kind", "relative"}, {"fraction", bound_}, {"absolute_below", absolute_below_}};
    case Kind::kAbsolute: return {{"kind", "absolute"}, {"bound", bound_}};
    case Kind::kDistance: return {{"kind", "distance"}, {"bound", bound_}};
    case Kind::kCandidateZero: return {{"kind", "candidate_zero"}};
    case Kind::kInfo: return {{"kind", "info"}};
  }
  return nullptr;
}

double ParityRow::DifferenceStandardError() const {
  return std::sqrt(reference_se * reference_se + candidate_se * candidate_se);
}

RowStatus ParityRow::Status(double sigmas) const {
  if (tolerance.kind() == Tolerance::Kind::kInfo) return RowStatus::kInfo;
  // A statistic neither engine has (NaN on both, e.g. the displacement of the episodes within 5 cm
  // when none came that close) is not judged; one that only one engine has fails.
  const auto is_nan = [](double v) { return std::isnan(v); };
  if (std::all_of(reference.begin(), reference.end(), is_nan) && std::all_of(candidate.begin(), candidate.end(), is_nan)) {
    return RowStatus::kInfo;
  }
  for (double v : reference) if (!std::isfinite(v)) return RowStatus::kFail;
  for (double v : candidate) if (!std::isfinite(v)) return RowStatus::kFail;
  return Deviation() <= tolerance.Allowed(reference, sigmas * DifferenceStandardError()) ? RowStatus::kPass
                                                                                          : RowStatus::kFail;
}

std::string ParityRow::Comparison() const {
  if (reference.size() != 1) return fmt::format("{:.{}f} {} apart", Deviation(), digits, unit);
  const double r = reference.front(), c = candidate.front();
  const bool ratio = tolerance.kind() == Tolerance::Kind::kRelative ||
                     (tolerance.kind() == Tolerance::Kind::kInfo && unit != "");
  if (ratio && r != 0.0 && !(tolerance.absolute_below() > 0 && std::fabs(r) < tolerance.absolute_below())) {
    return fmt::format("×{:.2f}", c / r);
  }
  return fmt::format("{:+.{}f}", c - r, digits);
}

int ParityTable::Count(RowStatus status, double sigmas) const {
  return static_cast<int>(
      std::count_if(rows.begin(), rows.end(), [&](const ParityRow& row) { return row.Status(sigmas) == status; }));
}

const ParityRow* ParityTable::Find(const std::string& id) const {
  for (const auto& row : rows) if (row.id == id) return &row;
  return nullptr;
}

std::vector<ParityRow> PairRows(const std::vector<Measurement>& reference, const std::vector<Measurement>& candidate) {
  std::map<std::string, const Measurement*> by_id;
  for (const auto& m : candidate) {
    if (!by_id.emplace(m.id, &m).second) throw std::logic_error("parity: duplicate row id " + m.id);
  }
  if (reference.size() != candidate.size()) throw std::logic_error("parity: the engines gave different row lists");
  std::vector<ParityRow> rows;
  for (const auto& r : reference) {
    const auto it = by_id.find(r.id);
    if (it == by_id.end()) throw std::logic_error("parity: row " + r.id + " measured on one engine only");
    const Measurement& c = *it->second;
    if (r.value.size() != c.value.size()) throw std::logic_error("parity: row " + r.id + " has different sizes");
    ParityRow row;
    row.id = r.id;
    row.group = r.group;
    row.label = r.label;
    row.unit = r.unit;
    row.tolerance = r.tolerance;
    row.digits = r.digits;
    row.reference = r.value;
    row.candidate = c.value;
    row.reference_se = r.standard_error;
    row.candidate_se = c.standard_error;
    rows.push_back(std::move(row));
  }
  return rows;
}

std::string FormatValue(const std::vector<double>& value, int digits) {
  if (value.size() == 1) return fmt::format("{:.{}f}", value.front(), digits);
  std::string out = "(";
  for (size_t i = 0; i < value.size(); ++i) out += fmt::format("{}{:.{}f}", i ? ", " : "", value[i], digits);
  return out + ")";
}

std::string StatusMark(RowStatus status) {
  switch (status) {
    case RowStatus::kPass: return "pass";
    case RowStatus::kFail: return "FAIL";
    case RowStatus::kInfo: return "info";
  }
  return "?";
}

namespace {

// Pads every column to its widest cell so the markdown reads as a plain table on a terminal.
std::string PaddedTable(const std::vector<std::vector<std::string>>& cells) {
  std::vector<size_t> width(cells.front().size(), 0);
  auto length = [](const std::string& s) {  // display width: count UTF-8 code points
    size_t n = 0;
    for (unsigned char ch : s) n += (ch & 0xC0) != 0x80;
    return n;
  };
  for (const auto& line : cells) {
    for (size_t i = 0; i < line.size(); ++i) width[i] = std::max(width[i], length(line[i]));
  }
  std::string out;
  for (size_t r = 0; r < cells.size(); ++r) {
    out += "|";
    for (size_t i = 0; i < cells[r].size(); ++i) {
      out += " " + cells[r][i] + std::string(width[i] - length(cells[r][i]), ' ') + " |";
    }
    out += "\n";
    if (r == 0) {
      out += "|";
      for (size_t w : width) out += std::string(w + 2, '-') + "|";
      out += "\n";
    }
  }
  return out;
}

}  // namespace

std::string FormatMarkdown(const ParityTable& table) {
  std::string out = fmt::format("{}: {} (reference) vs {} (candidate); {} rows: {} pass, {} fail, {} info\n",
                                table.env, table.reference.label, table.candidate.label, table.rows.size(),
                                table.Count(RowStatus::kPass), table.Count(RowStatus::kFail),
                                table.Count(RowStatus::kInfo));
  std::vector<std::string> groups;
  for (const auto& row : table.rows) {
    if (std::find(groups.begin(), groups.end(), row.group) == groups.end()) groups.push_back(row.group);
  }
  for (const auto& group : groups) {
    std::vector<std::vector<std::string>> cells = {
        {"statistic", "unit", table.reference.label, table.candidate.label, "comparison", "tolerance", "verdict"}};
    for (const auto& row : table.rows) {
      if (row.group != group) continue;
      cells.push_back({row.label, row.unit, FormatValue(row.reference, row.digits),
                       FormatValue(row.candidate, row.digits), row.Comparison(), row.tolerance.Describe(row.unit),
                       StatusMark(row.Status())});
    }
    out += "\n#### " + table.env + ": " + group + "\n\n" + PaddedTable(cells);
  }
  return out;
}

nlohmann::json TableToJson(const ParityTable& table) {
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& row : table.rows) {
    rows.push_back({{"id", row.id},
                    {"group", row.group},
                    {"label", row.label},
                    {"unit", row.unit},
                    {"reference", row.reference.size() == 1 ? nlohmann::json(row.reference.front())
                                                            : nlohmann::json(row.reference)},
                    {"candidate", row.candidate.size() == 1 ? nlohmann::json(row.candidate.front())
                                                            : nlohmann::json(row.candidate)},
                    {"reference_standard_error", row.reference_se},
                    {"candidate_standard_error", row.candidate_se},
                    {"deviation", row.Deviation()},
                    {"comparison", row.Comparison()},
                    {"tolerance", row.tolerance.ToJson()},
                    {"status", StatusMark(row.Status()) == "FAIL" ? "fail" : StatusMark(row.Status())}});
  }
  return {{"env", table.env},
          {"reference", {{"label", table.reference.label}, {"params", table.reference.params}}},
          {"candidate", {{"label", table.candidate.label}, {"params", table.candidate.params}}},
          {"settings", table.settings},
          {"summary",
           {{"rows", table.rows.size()},
            {"pass", table.Count(RowStatus::kPass)},
            {"fail", table.Count(RowStatus::kFail)},
            {"info", table.Count(RowStatus::kInfo)}}},
          {"rows", rows}};
}

}  // namespace optionher::parity
