// Parity rows: one statistic measured on a reference and a candidate engine, its tolerance and
// the verdict; the table the `parity` command prints (text/markdown) and writes (JSON).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace optionher::parity {

// How far the candidate may be from the reference.
class Tolerance {
 public:
  enum class Kind {
    kRelative,       // |c − r| ≤ fraction · |r|; or ≤ absolute_below when |r| < absolute_below
    kAbsolute,       // |c − r| ≤ bound
    kDistance,       // ‖c − r‖₂ ≤ bound (positions)
    kCandidateZero,  // c = 0 whatever the reference shows (blow-ups)
    kInfo,           // shown, never judged
  };
  static Tolerance Relative(double fraction, double absolute_below = 0.0);
  static Tolerance Absolute(double bound);
  static Tolerance Distance(double bound);
  static Tolerance CandidateZero();
  static Tolerance Info();

  Kind kind() const { return kind_; }
  double bound() const { return bound_; }
  double absolute_below() const { return absolute_below_; }
  // The deviation this tolerance measures: |c − r|, ‖c − r‖ or |c|.
  double Deviation(const std::vector<double>& reference, const std::vector<double>& candidate) const;
  // The largest allowed deviation, widened by `allowance` (a sampling error the caller grants).
  double Allowed(const std::vector<double>& reference, double allowance = 0.0) const;
  std::string Describe(const std::string& unit) const;  // "±25 %", "±0.02", "≤ 0.05 m", "= 0", "—"
  nlohmann::json ToJson() const;

 private:
  Tolerance(Kind kind, double bound, double absolute_below)
      : kind_(kind), bound_(bound), absolute_below_(absolute_below) {}
  Kind kind_;
  double bound_;
  double absolute_below_;
};

// One statistic as measured on one engine.
struct Measurement {
  std::string id;             // stable key, unique within a task: "pressing/ay=1/az=-0.05"
  std::string group;          // section of the table: "pressing on the table"
  std::string label;          // what the reader sees
  std::string unit;           // "mm/step", "m", "rad", "" for fractions and ratios
  std::vector<double> value;  // one number, or (x, y, z)
  Tolerance tolerance = Tolerance::Info();
  int digits = 3;               // decimals when printed
  double standard_error = 0.0;  // sampling error of a random-policy statistic; 0 when deterministic
};

enum class RowStatus { kPass, kFail, kInfo };

struct ParityRow {
  std::string id, group, label, unit;
  Tolerance tolerance = Tolerance::Info();
  int digits = 3;
  std::vector<double> reference, candidate;
  double reference_se = 0.0, candidate_se = 0.0;

  double Deviation() const { return tolerance.Deviation(reference, candidate); }
  // Sampling error of the difference (both sides taken as independent, which over-states it:
  // the engines see the same actions).
  double DifferenceStandardError() const;
  // Judged with `sigmas` standard errors of the difference added to the tolerance (0: as the
  // tolerance says, what the command reports).
  RowStatus Status(double sigmas = 0.0) const;
  std::string Comparison() const;  // "×0.96", "+0.004", "0.012 m apart"
};

struct EngineSide {
  std::string label;  // "mujoco", "bullet"
  nlohmann::json params = nlohmann::json::object();
};

struct ParityTable {
  std::string env;
  EngineSide reference, candidate;
  nlohmann::json settings = nlohmann::json::object();  // episode counts and seed
  std::vector<ParityRow> rows;

  int Count(RowStatus status, double sigmas = 0.0) const;
  const ParityRow* Find(const std::string& id) const;
};

// Pairs the two engines' measurements by id. Throws std::logic_error when the lists differ in
// their ids (the probes are the same code on both sides).
std::vector<ParityRow> PairRows(const std::vector<Measurement>& reference, const std::vector<Measurement>& candidate);

std::string FormatValue(const std::vector<double>& value, int digits);
std::string StatusMark(RowStatus status);  // "pass", "FAIL", "info"

// The table as markdown, one section per group, columns padded so it reads as text too.
std::string FormatMarkdown(const ParityTable& table);
nlohmann::json TableToJson(const ParityTable& table);

}  // namespace optionher::parity
