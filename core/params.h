// Typed parameter schemas for plugins, and the validated values a factory receives.
//
// A plugin declares its parameters once (name, type, default, range or choices, one-line doc).
// Manifests are checked against the schema before anything is built; the resolved values,
// defaults included, are what the run records and what the factory reads.
#pragma once

#include <nlohmann/json.hpp>

#include "core/errors.h"

#include <optional>
#include <string>
#include <vector>

namespace optionher {

using Json = nlohmann::json;

enum class ParamType { kInt, kDouble, kBool, kString, kIntList, kDoubleList };

std::string ParamTypeName(ParamType type);

struct ParamSpec {
  std::string name;
  ParamType type = ParamType::kDouble;
  Json default_value;                  // must satisfy the spec itself (checked at registration)
  std::optional<double> min, max;      // bounds for numbers (and list elements)
  bool min_open = false, max_open = false;  // exclusive bound: x > min, x < max
  std::vector<std::string> choices;    // allowed strings for kString; empty = any
  std::string doc;
  // What runs recorded before this parameter existed ran with, where that differs from
  // default_value (the parameter came with a change of default behaviour); unset: the default.
  std::optional<Json> legacy_value;
  // With a name, the legacy value held only for the runs whose parameter `legacy_when` (of the
  // same plugin) was `legacy_when_value`; the others ran with the default (the change touched an
  // engine or mode only).
  std::string legacy_when;
  Json legacy_when_value;
};

// Builder helpers so a schema reads as a table:
//   {Range(IntParam("options", 2, "number of options"), 1, 64),
//    Range(DoubleParam("lr", 1e-4, "step size"), 0, 1, Open::kMin), ...}
ParamSpec IntParam(std::string name, long long default_value, std::string doc);
ParamSpec DoubleParam(std::string name, double default_value, std::string doc);
ParamSpec BoolParam(std::string name, bool default_value, std::string doc);
ParamSpec StringParam(std::string name, std::string default_value, std::string doc);
ParamSpec ChoiceParam(std::string name, std::string default_value, std::vector<std::string> choices,
                      std::string doc);
ParamSpec IntListParam(std::string name, std::vector<long long> default_value, std::string doc);
ParamSpec DoubleListParam(std::string name, std::vector<double> default_value, std::string doc);

// Which bounds of a Range exclude their value: Range(p, 0, 1) is [0, 1], Range(p, 0, 1, Open::kMin)
// is (0, 1], Open::kMax is [0, 1), Open::kBoth is (0, 1); Range(p, 0, std::nullopt, Open::kMin) is > 0.
enum class Open { kNone, kMin, kMax, kBoth };

// Sets the bounds of a copy of `spec` (so it wraps a temporary).
ParamSpec Range(ParamSpec spec, std::optional<double> min, std::optional<double> max, Open open = Open::kNone);

// Sets the legacy value of a copy of `spec` (see ParamSpec::legacy_value), optionally only for
// runs whose parameter `when` had the value `when_value`.
ParamSpec Legacy(ParamSpec spec, Json legacy_value);
ParamSpec Legacy(ParamSpec spec, Json legacy_value, std::string when, Json when_value);

// The value a run that does not record `spec` ran with: its legacy value where that applies,
// else its default. `sibling_value` is what the run ran with at the parameter a conditional legacy
// value names (nullopt: not known, and then the legacy value is assumed).
const Json& ValueWhenUnrecorded(const ParamSpec& spec, const std::optional<Json>& sibling_value = std::nullopt);

// The bounds as a person reads them: "[1, 64]", "(0, 1]", "> 0", "<= 10"; "" when unbounded.
std::string RangeText(const ParamSpec& spec);

using Schema = std::vector<ParamSpec>;

// Checks `given` (a JSON object; null means {}) against `schema`, fills in defaults and returns
// the resolved object. Throws ValidationError naming `path` + key on unknown keys (with the
// nearest known key), wrong types, out-of-range numbers, bad choices, and NaN/Inf; with several
// problems, ValidationErrors listing them all (core/errors.h). `reserved` keys (e.g. "name") are
// skipped.
Json ResolveParams(const Schema& schema, const Json& given, const std::string& path,
                   const std::vector<std::string>& reserved = {"name"});

// ResolveParams that adds every problem to `errors` instead of throwing; a parameter with a
// problem keeps its default in the result.
Json ResolveParamsCollecting(const Schema& schema, const Json& given, const std::string& path,
                             std::vector<ValidationError>* errors,
                             const std::vector<std::string>& reserved = {"name"});

// Throws std::logic_error if a schema is self-inconsistent (duplicate names, bad default).
void CheckSchema(const Schema& schema, const std::string& owner);

// Schema as JSON (for `list --json` and docs).
Json SchemaToJson(const Schema& schema);

// Read-only view over resolved parameter values. Accessors throw std::logic_error on a name the
// schema does not declare: that is a plugin bug, not user input.
class Params {
 public:
  Params() : values_(Json::object()) {}
  explicit Params(Json resolved) : values_(std::move(resolved)) {}

  long long Int(const std::string& name) const;
  double Double(const std::string& name) const;
  bool Bool(const std::string& name) const;
  const std::string& String(const std::string& name) const;
  std::vector<long long> IntList(const std::string& name) const;
  std::vector<double> DoubleList(const std::string& name) const;
  bool Has(const std::string& name) const { return values_.contains(name); }
  const Json& json() const { return values_; }

 private:
  const Json& At(const std::string& name) const;
  Json values_;
};

}  // namespace optionher
