#include "core/params.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

#include <fmt/format.h>

#include "core/errors.h"
#include "core/suggest.h"

namespace optionher {

std::string ParamTypeName(ParamType type) {
  switch (type) {
    case ParamType::kInt: return "int";
    case ParamType::kDouble: return "double";
    case ParamType::kBool: return "bool";
    case ParamType::kString: return "string";
    case ParamType::kIntList: return "int list";
    case ParamType::kDoubleList: return "double list";
  }
  return "?";
}

namespace {

ParamSpec Make(std::string name, ParamType type, Json def, std::string doc) {
  ParamSpec s;
  s.name = std::move(name);
  s.type = type;
  s.default_value = std::move(def);
  s.doc = std::move(doc);
  return s;
}

std::string Describe(const Json& v) {
  std::string s = v.dump();
  return s.size() > 60 ? s.substr(0, 57) + "..." : s;
}

// Checks one number against the spec's bounds and finiteness.
void CheckNumber(const ParamSpec& spec, double x, const std::string& where) {
  if (!std::isfinite(x)) throw ValidationError(where, "must be a finite number, got " + std::to_string(x));
  const bool below = spec.min && (spec.min_open ? x <= *spec.min : x < *spec.min);
  const bool above = spec.max && (spec.max_open ? x >= *spec.max : x > *spec.max);
  if (below || above) {
    throw ValidationError(where, fmt::format("{} is out of range: allowed {}", x, RangeText(spec)));
  }
}

Json CheckScalar(const ParamSpec& spec, ParamType type, const Json& v, const std::string& where) {
  const std::string expected = "expected " + ParamTypeName(type) + ", got " + Describe(v);
  switch (type) {
    case ParamType::kInt: {
      // Accept 3.0 as 3, but never silently truncate 3.5.
      if (v.is_number_integer()) {
        CheckNumber(spec, static_cast<double>(v.get<long long>()), where);
        return v.get<long long>();
      }
      if (v.is_number_float() && std::isfinite(v.get<double>()) &&
          std::floor(v.get<double>()) == v.get<double>() && std::fabs(v.get<double>()) < 9e15) {
        CheckNumber(spec, v.get<double>(), where);
        return static_cast<long long>(v.get<double>());
      }
      throw ValidationError(where, expected);
    }
    case ParamType::kDouble:
      if (!v.is_number()) throw ValidationError(where, expected);
      CheckNumber(spec, v.get<double>(), where);
      return v.get<double>();
    case ParamType::kBool:
      if (!v.is_boolean()) throw ValidationError(where, expected);
      return v;
    case ParamType::kString:
      if (!v.is_string()) throw ValidationError(where, expected);
      if (!spec.choices.empty()) {
        const auto s = v.get<std::string>();
        bool ok = false;
        for (const auto& c : spec.choices) ok = ok || c == s;
        if (!ok) {
          throw ValidationError(where, "'" + s + "' is not allowed; choose one of: " +
                                           JoinNames(spec.choices) + "." + DidYouMean(s, spec.choices));
        }
      }
      return v;
    default:
      throw std::logic_error("CheckScalar on list type");
  }
}

Json CheckValue(const ParamSpec& spec, const Json& v, const std::string& where) {
  if (spec.type == ParamType::kIntList || spec.type == ParamType::kDoubleList) {
    if (!v.is_array()) {
      throw ValidationError(where, "expected " + ParamTypeName(spec.type) + ", got " + Describe(v));
    }
    const ParamType element = spec.type == ParamType::kIntList ? ParamType::kInt : ParamType::kDouble;
    Json out = Json::array();
    for (size_t i = 0; i < v.size(); ++i) {
      out.push_back(CheckScalar(spec, element, v[i], fmt::format("{}[{}]", where, i)));
    }
    return out;
  }
  return CheckScalar(spec, spec.type, v, where);
}

}  // namespace

ParamSpec IntParam(std::string name, long long d, std::string doc) {
  return Make(std::move(name), ParamType::kInt, d, std::move(doc));
}
ParamSpec DoubleParam(std::string name, double d, std::string doc) {
  return Make(std::move(name), ParamType::kDouble, d, std::move(doc));
}
ParamSpec BoolParam(std::string name, bool d, std::string doc) {
  return Make(std::move(name), ParamType::kBool, d, std::move(doc));
}
ParamSpec StringParam(std::string name, std::string d, std::string doc) {
  return Make(std::move(name), ParamType::kString, std::move(d), std::move(doc));
}
ParamSpec ChoiceParam(std::string name, std::string d, std::vector<std::string> choices, std::string doc) {
  ParamSpec s = Make(std::move(name), ParamType::kString, std::move(d), std::move(doc));
  s.choices = std::move(choices);
  return s;
}
ParamSpec IntListParam(std::string name, std::vector<long long> d, std::string doc) {
  return Make(std::move(name), ParamType::kIntList, d, std::move(doc));
}
ParamSpec DoubleListParam(std::string name, std::vector<double> d, std::string doc) {
  return Make(std::move(name), ParamType::kDoubleList, d, std::move(doc));
}
ParamSpec Range(ParamSpec spec, std::optional<double> min, std::optional<double> max, Open open) {
  spec.min = min;
  spec.max = max;
  spec.min_open = open == Open::kMin || open == Open::kBoth;
  spec.max_open = open == Open::kMax || open == Open::kBoth;
  return spec;
}

ParamSpec Legacy(ParamSpec spec, Json legacy_value) {
  spec.legacy_value = std::move(legacy_value);
  return spec;
}

ParamSpec Legacy(ParamSpec spec, Json legacy_value, std::string when, Json when_value) {
  spec.legacy_value = std::move(legacy_value);
  spec.legacy_when = std::move(when);
  spec.legacy_when_value = std::move(when_value);
  return spec;
}

const Json& ValueWhenUnrecorded(const ParamSpec& spec, const std::optional<Json>& sibling_value) {
  if (!spec.legacy_value) return spec.default_value;
  if (!spec.legacy_when.empty() && sibling_value && *sibling_value != spec.legacy_when_value) return spec.default_value;
  return *spec.legacy_value;
}

std::string RangeText(const ParamSpec& spec) {
  if (spec.min && spec.max) {
    return fmt::format("{}{}, {}{}", spec.min_open ? "(" : "[", *spec.min, *spec.max, spec.max_open ? ")" : "]");
  }
  if (spec.min) return fmt::format("{} {}", spec.min_open ? ">" : ">=", *spec.min);
  if (spec.max) return fmt::format("{} {}", spec.max_open ? "<" : "<=", *spec.max);
  return "";
}

Json ResolveParams(const Schema& schema, const Json& given, const std::string& path,
                   const std::vector<std::string>& reserved) {
  std::vector<ValidationError> errors;
  Json out = ResolveParamsCollecting(schema, given, path, &errors, reserved);
  ThrowIfAny(std::move(errors));
  return out;
}

Json ResolveParamsCollecting(const Schema& schema, const Json& given, const std::string& path,
                             std::vector<ValidationError>* errors, const std::vector<std::string>& reserved) {
  const Json& in = given.is_null() ? Json::object() : given;
  Json out = Json::object();
  if (!in.is_object()) {
    errors->emplace_back(path, "expected an object, got " + Describe(in));
    for (const auto& spec : schema) out[spec.name] = spec.default_value;
    return out;
  }
  std::vector<std::string> known;
  for (const auto& spec : schema) known.push_back(spec.name);
  const auto join = [&](const std::string& key) { return path.empty() ? key : path + "." + key; };
  for (const auto& [key, value] : in.items()) {
    bool is_reserved = false;
    for (const auto& r : reserved) is_reserved = is_reserved || r == key;
    if (is_reserved) continue;
    bool is_known = false;
    for (const auto& k : known) is_known = is_known || k == key;
    if (!is_known) {
      errors->emplace_back(join(key), "unknown parameter." + DidYouMean(key, known) +
                                          " Known parameters: " + JoinNames(known) + ".");
    }
  }
  for (const auto& spec : schema) {
    const auto it = in.find(spec.name);
    out[spec.name] = spec.default_value;
    if (it == in.end()) continue;
    try {
      out[spec.name] = CheckValue(spec, *it, join(spec.name));
    } catch (const ValidationError& e) {
      errors->push_back(e);
    }
  }
  return out;
}

void CheckSchema(const Schema& schema, const std::string& owner) {
  std::set<std::string> seen;
  for (const auto& spec : schema) {
    if (!seen.insert(spec.name).second) {
      throw std::logic_error(owner + ": parameter '" + spec.name + "' declared twice");
    }
    try {
      CheckValue(spec, spec.default_value, spec.name);
    } catch (const ValidationError& e) {
      throw std::logic_error(owner + ": default of '" + spec.name + "' violates its own spec: " + e.what());
    }
    if (spec.legacy_value) {
      try {
        CheckValue(spec, *spec.legacy_value, spec.name);
      } catch (const ValidationError& e) {
        throw std::logic_error(owner + ": legacy value of '" + spec.name + "' violates its own spec: " + e.what());
      }
    }
    if (!spec.legacy_when.empty()) {
      const auto named = std::find_if(schema.begin(), schema.end(),
                                      [&](const ParamSpec& other) { return other.name == spec.legacy_when; });
      if (named == schema.end()) {
        throw std::logic_error(owner + ": the legacy value of '" + spec.name + "' depends on '" + spec.legacy_when +
                               "', which the schema does not declare");
      }
      try {
        CheckValue(*named, spec.legacy_when_value, named->name);
      } catch (const ValidationError& e) {
        throw std::logic_error(owner + ": the legacy value of '" + spec.name + "' depends on a value '" +
                               spec.legacy_when + "' cannot take: " + e.what());
      }
    }
  }
}

Json SchemaToJson(const Schema& schema) {
  Json out = Json::array();
  for (const auto& s : schema) {
    Json p = {{"name", s.name}, {"type", ParamTypeName(s.type)}, {"default", s.default_value}, {"doc", s.doc}};
    if (s.min) p["min"] = *s.min;
    if (s.max) p["max"] = *s.max;
    if (s.min && s.min_open) p["min_exclusive"] = true;
    if (s.max && s.max_open) p["max_exclusive"] = true;
    if (!s.choices.empty()) p["choices"] = s.choices;
    if (s.legacy_value) {
      p["before_added"] = *s.legacy_value;
      if (!s.legacy_when.empty()) p["before_added_when"] = {{s.legacy_when, s.legacy_when_value}};
    }
    out.push_back(p);
  }
  return out;
}

const Json& Params::At(const std::string& name) const {
  const auto it = values_.find(name);
  if (it == values_.end()) throw std::logic_error("parameter '" + name + "' is not in the schema");
  return *it;
}
long long Params::Int(const std::string& name) const { return At(name).get<long long>(); }
double Params::Double(const std::string& name) const { return At(name).get<double>(); }
bool Params::Bool(const std::string& name) const { return At(name).get<bool>(); }
const std::string& Params::String(const std::string& name) const {
  return At(name).get_ref<const std::string&>();
}
std::vector<long long> Params::IntList(const std::string& name) const {
  return At(name).get<std::vector<long long>>();
}
std::vector<double> Params::DoubleList(const std::string& name) const {
  return At(name).get<std::vector<double>>();
}

}  // namespace optionher
