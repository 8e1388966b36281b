#include "core/manifest.h"

#include <cctype>
#include <cmath>
#include <map>
#include <regex>
#include <set>

#include <fmt/format.h>

#include "core/errors.h"
#include "core/registry.h"
#include "core/suggest.h"

namespace optionher {

namespace {

const std::vector<std::string> kTopLevelKeys = {"name", "description", "env", "algorithm",
                                                "wrappers", "relabel", "run", "sweep"};
// The paper's goal-selection strategy, used when wrappers are given without "relabel".
constexpr const char* kDefaultRelabel = "future_paper";

std::string TypeName(const Json& v) {
  if (v.is_null()) return "null";
  if (v.is_boolean()) return "a boolean";
  if (v.is_number()) return "a number";
  if (v.is_string()) return "a string";
  if (v.is_array()) return "a list";
  return "an object";
}

// Plugin blocks are {"name": "...", <params>} or the shorthand "name". Adds every problem to
// `errors`; nullopt when the block names no known plugin.
std::optional<PluginRef> ResolvePlugin(const Json& block, const std::string& kind, const std::string& path,
                                       std::vector<ValidationError>* errors) {
  Json obj = block.is_string() ? Json{{"name", block}} : block;
  if (!obj.is_object()) {
    errors->emplace_back(path, "expected a plugin object {\"name\": ..., <parameters>} or a name, got " +
                                   TypeName(block));
    return std::nullopt;
  }
  const auto name_it = obj.find("name");
  if (name_it == obj.end() || !name_it->is_string()) {
    errors->emplace_back(path + ".name", "missing plugin name (a string). Known " + kind +
                                             " plugins: " + JoinNames(Catalogue::Get().Names(kind)) + ".");
    return std::nullopt;
  }
  const std::string name = *name_it;
  const PluginInfo* info = nullptr;
  try {
    info = &Catalogue::Get().Find(kind, name);
  } catch (const UserError& e) {
    errors->emplace_back(path + ".name", e.what());
    return std::nullopt;
  }
  return PluginRef{name, ResolveParamsCollecting(info->schema, obj, path, errors)};
}

Json PluginToJson(const PluginRef& ref) {
  Json out = ref.params;
  out["name"] = ref.name;
  return out;
}

// Names become folder names (results/<name>, <sweep>/<cell id>): short, and made only of
// characters every file system and shell takes as they are.
constexpr size_t kMaxNameLength = 100;
// A cell id joins a variant label and grid labels; NAME_MAX is 255 bytes on common file systems.
constexpr size_t kMaxCellIdLength = 200;
// Files of a sweep folder that a cell folder must not replace (compared ignoring case, for
// case-insensitive file systems).
const std::vector<std::string> kReservedCellIds = {"sweep.json", "sweep.lock"};

// Adds a problem to `errors` unless `v` is a usable name; true when it is.
bool CheckName(const Json& v, const std::string& path, std::vector<ValidationError>* errors) {
  if (!v.is_string()) {
    errors->emplace_back(path, "expected a string, got " + TypeName(v));
    return false;
  }
  const std::string name = v.get<std::string>();
  static const std::regex kSafe("[A-Za-z0-9][A-Za-z0-9_.-]*");
  if (!std::regex_match(name, kSafe)) {
    errors->emplace_back(path, "'" + name + "' is not a valid name: use letters, digits, '_', '.', '-' (no spaces), "
                                            "starting with a letter or digit");
    return false;
  }
  if (name.size() > kMaxNameLength) {
    errors->emplace_back(path, fmt::format("'{}...' is {} characters long; names become folder names, so at most {}",
                                           name.substr(0, 20), name.size(), kMaxNameLength));
    return false;
  }
  return true;
}

std::string Lowercase(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// Dotted parameter path -> components, keeping empty ones ("a..b", "a." and "" have some) so that
// they are refused rather than silently dropped.
std::vector<std::string> SplitPath(const std::string& path) {
  std::vector<std::string> parts;
  size_t start = 0;
  while (true) {
    const size_t dot = path.find('.', start);
    parts.push_back(path.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return parts;
}

// Throws UserError unless every component of `path` is non-empty.
void CheckPath(const std::string& path) {
  if (path.empty()) throw UserError("empty parameter path (expected e.g. algorithm.options)");
  for (const std::string& part : SplitPath(path)) {
    if (part.empty()) {
      throw UserError("'" + path + "': empty component in the path (a leading, trailing or doubled '.')");
    }
  }
}

// A path a sweep cell sets: usable, and not inside the sweep block (a cell cannot redefine the
// sweep that makes it).
void CheckCellPath(const std::string& path) {
  CheckPath(path);
  if (SplitPath(path).front() == "sweep") throw UserError("'" + path + "': a sweep cell cannot change the sweep block");
}

bool IsIndex(const std::string& s) {
  return !s.empty() && s.find_first_not_of("0123456789") == std::string::npos;
}

// Adds every problem of a sweep block to `errors`.
void ValidateSweep(const Json& sweep, std::vector<ValidationError>* errors) {
  if (!sweep.is_object()) {
    errors->emplace_back("sweep", "expected an object with 'grid' and/or 'variants'");
    return;
  }
  for (const auto& [key, value] : sweep.items()) {
    if (key != "grid" && key != "variants") {
      errors->emplace_back("sweep." + key,
                           "unknown key." + DidYouMean(key, {"grid", "variants"}) + " Known keys: grid, variants.");
    }
  }
  const auto check_cell_path = [&](const std::string& path, const std::string& where) {
    try {
      CheckCellPath(path);
    } catch (const UserError& e) {
      errors->emplace_back(where, e.what());
    }
  };
  if (sweep.contains("grid")) {
    const Json& grid = sweep["grid"];
    if (!grid.is_object()) {
      errors->emplace_back("sweep.grid", "expected an object {\"path\": [values...]}");
    } else {
      for (const auto& [path, values] : grid.items()) {
        check_cell_path(path, "sweep.grid");
        if (!values.is_array() || values.empty()) {
          errors->emplace_back("sweep.grid." + path, "expected a non-empty list of values");
        }
      }
    }
  }
  if (sweep.contains("variants")) {
    const Json& variants = sweep["variants"];
    if (!variants.is_array() || variants.empty()) {
      errors->emplace_back("sweep.variants", "expected a non-empty list of {\"label\": ..., \"set\": {...}}");
      return;
    }
    std::set<std::string> labels;
    for (size_t i = 0; i < variants.size(); ++i) {
      const std::string where = fmt::format("sweep.variants[{}]", i);
      const Json& v = variants[i];
      if (!v.is_object()) {
        errors->emplace_back(where, "expected {\"label\": ..., \"set\": {...}}");
        continue;
      }
      for (const auto& [key, value] : v.items()) {
        if (key != "label" && key != "set") {
          errors->emplace_back(where + "." + key, "unknown key." + DidYouMean(key, {"label", "set"}) +
                                                      " Known keys: label, set.");
        }
      }
      if (!v.contains("label")) {
        errors->emplace_back(where + ".label", "missing variant label");
      } else if (CheckName(v["label"], where + ".label", errors) &&
                 !labels.insert(Lowercase(v["label"].get<std::string>())).second) {
        errors->emplace_back(where + ".label", "duplicate variant label '" + v["label"].get<std::string>() +
                                                   "' (labels name folders, so they must differ in more than case)");
      }
      if (!v.contains("set") || !v["set"].is_object()) {
        errors->emplace_back(where + ".set", "expected an object {\"path\": value}");
        continue;
      }
      for (const auto& [path, value] : v["set"].items()) check_cell_path(path, where + ".set");
    }
  }
}

std::string ValueLabel(const Json& v) {
  std::string s;
  if (v.is_string()) {
    s = v.get<std::string>();
  } else if (v.is_number_float()) {
    s = fmt::format("{}", v.get<double>());
  } else {
    s = v.dump();
  }
  std::string safe;
  for (char c : s) safe += (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_') ? c : '_';
  return safe;
}

// An algorithm declares how many hindsight wrappers it can drive (PluginInfo::max_wrappers): a
// wrapper it would ignore is an error, not a silent no-op.
void CheckWrapperCount(const Manifest& m, std::vector<ValidationError>* errors) {
  if (m.algorithm.name.empty()) return;  // the algorithm itself is already reported
  const PluginInfo& info = Catalogue::Get().Find("algorithm", m.algorithm.name);
  if (info.max_wrappers < 0 || static_cast<int>(m.wrappers.size()) <= info.max_wrappers) return;
  std::vector<std::string> able;
  for (const PluginInfo* other : Catalogue::Get().List("algorithm")) {
    if (other->max_wrappers < 0 || other->max_wrappers >= static_cast<int>(m.wrappers.size())) able.push_back(other->name);
  }
  const std::string what = info.max_wrappers == 0 ? "does not use hindsight wrappers"
                                                  : fmt::format("drives at most {} wrapper(s)", info.max_wrappers);
  errors->emplace_back("wrappers", fmt::format("algorithm '{}' {}, and this manifest has {}; remove wrappers or use "
                                               "an algorithm that drives them: {}",
                                               m.algorithm.name, what, m.wrappers.size(), JoinNames(able)));
}

}  // namespace

const Schema& RunSchema() {
  // Upper bounds keep every count inside the integer types the runner and learners use.
  constexpr double kMaxCount = 1e9;
  static const Schema schema = {
      Range(IntParam("iterations", 100, "training iterations (one iteration = one rollout + one update)"), 1,
            kMaxCount),
      IntListParam("seeds", {0}, "seeds to run; each (config, seed) is one cell of a sweep"),
      StringParam("output", "", "results folder (default: results/<name>)"),
      Range(IntParam("checkpoint_every", 10, "checkpoint period in iterations (0: only at the end)"), 0, kMaxCount),
      Range(IntParam("eval_every", 0, "deterministic evaluation on separate episodes every N iterations (0: off)"),
            0, kMaxCount),
      Range(IntParam("eval_episodes", 10, "episodes per evaluation"), 1, kMaxCount),
      Range(IntParam("log_every", 10, "plain progress line period (iterations) when not on a terminal"), 1,
            kMaxCount),
      StringParam("init_from", "",
                  "start from the learner state of this run folder's latest checkpoint (or of <folder>/seed_<s>), "
                  "in this manifest's env; empty: start afresh"),
  };
  return schema;
}

Json Manifest::ToJson() const {
  Json out = Json::object();
  out["name"] = name;
  out["description"] = description;
  out["env"] = PluginToJson(env);
  out["algorithm"] = PluginToJson(algorithm);
  out["wrappers"] = Json::array();
  for (const auto& w : wrappers) out["wrappers"].push_back(PluginToJson(w));
  out["relabel"] = relabel ? PluginToJson(*relabel) : Json();
  out["run"] = {{"iterations", run.iterations},         {"seeds", run.seeds},
                {"output", run.output},                 {"checkpoint_every", run.checkpoint_every},
                {"eval_every", run.eval_every},         {"eval_episodes", run.eval_episodes},
                {"log_every", run.log_every}};
  // Written only when set, so the manifests of runs that start afresh stay as they always were.
  if (!run.init_from.empty()) out["run"]["init_from"] = run.init_from;
  if (!sweep.empty()) out["sweep"] = sweep;
  return out;
}

Manifest ResolveManifest(const Json& raw) {
  if (!raw.is_object()) throw ValidationError("", "a manifest is a JSON object, got " + TypeName(raw));
  // Every block is checked even after a problem, so that one validation names them all.
  std::vector<ValidationError> errors;
  for (const auto& [key, value] : raw.items()) {
    bool known = false;
    for (const auto& k : kTopLevelKeys) known = known || k == key;
    if (!known) {
      errors.emplace_back(key, "unknown key." + DidYouMean(key, kTopLevelKeys) +
                                   " Known keys: " + JoinNames(kTopLevelKeys) + ".");
    }
  }
  Manifest m;
  if (!raw.contains("name")) {
    errors.emplace_back("name", "missing experiment name (a string)");
  } else if (CheckName(raw["name"], "name", &errors)) {
    m.name = raw["name"];
  }
  if (raw.contains("description")) {
    if (!raw["description"].is_string()) {
      errors.emplace_back("description", "expected a string");
    } else {
      m.description = raw["description"];
    }
  }
  for (const auto& [kind, ref] : {std::pair<std::string, PluginRef*>{"env", &m.env}, {"algorithm", &m.algorithm}}) {
    if (!raw.contains(kind)) {
      errors.emplace_back(kind, "missing; known " + kind + " plugins: " + JoinNames(Catalogue::Get().Names(kind)) + ".");
    } else if (auto resolved = ResolvePlugin(raw[kind], kind, kind, &errors)) {
      *ref = *resolved;
    }
  }

  bool wrappers_given = false;
  if (raw.contains("wrappers") && !raw["wrappers"].is_null()) {
    const Json& ws = raw["wrappers"];
    if (!ws.is_array()) {
      errors.emplace_back("wrappers", "expected a list of wrapper plugins, got " + TypeName(ws));
    } else {
      wrappers_given = !ws.empty();
      std::vector<size_t> index;  // position in the manifest of each resolved wrapper
      for (size_t i = 0; i < ws.size(); ++i) {
        if (auto ref = ResolvePlugin(ws[i], "wrapper", fmt::format("wrappers[{}]", i), &errors)) {
          m.wrappers.push_back(*ref);
          index.push_back(i);
        }
      }
      // Symmetric: each later wrapper is checked against every earlier one, whichever declares it.
      for (size_t j = 0; j < m.wrappers.size(); ++j) {
        const auto& later = Catalogue::Get().Find("wrapper", m.wrappers[j].name);
        for (size_t i = 0; i < j; ++i) {
          const std::string reason = ConflictReason(Catalogue::Get().Find("wrapper", m.wrappers[i].name), later);
          if (reason.empty()) continue;
          errors.emplace_back(fmt::format("wrappers[{}]", index[j]),
                              fmt::format("'{}' cannot be combined with '{}' (wrappers[{}]): {}; use one of them",
                                          m.wrappers[j].name, m.wrappers[i].name, index[i], reason));
          break;
        }
      }
    }
  }
  CheckWrapperCount(m, &errors);
  if (raw.contains("relabel") && !raw["relabel"].is_null()) {
    if (!wrappers_given) {
      errors.emplace_back("relabel", "a relabel strategy has no effect without a hindsight wrapper "
                                     "(add \"wrappers\": [{\"name\": \"her\"}] or remove \"relabel\")");
    } else {
      m.relabel = ResolvePlugin(raw["relabel"], "relabel", "relabel", &errors);
    }
  } else if (wrappers_given) {
    m.relabel = ResolvePlugin(Json(kDefaultRelabel), "relabel", "relabel", &errors);
  }

  m.run = RunSettings{};
  const Json run = ResolveParamsCollecting(RunSchema(), raw.value("run", Json::object()), "run", &errors, {});
  m.run.iterations = run["iterations"];
  m.run.seeds = run["seeds"].get<std::vector<long long>>();
  if (m.run.seeds.empty()) errors.emplace_back("run.seeds", "needs at least one seed");
  for (size_t i = 0; i < m.run.seeds.size(); ++i) {
    if (m.run.seeds[i] < 0) errors.emplace_back(fmt::format("run.seeds[{}]", i), "seeds must be >= 0");
    for (size_t j = 0; j < i; ++j) {
      if (m.run.seeds[j] == m.run.seeds[i]) {
        errors.emplace_back(fmt::format("run.seeds[{}]", i), fmt::format("seed {} is listed twice", m.run.seeds[i]));
        break;
      }
    }
  }
  m.run.output = run["output"].get<std::string>().empty() ? "results/" + m.name : run["output"].get<std::string>();
  m.run.checkpoint_every = run["checkpoint_every"];
  m.run.eval_every = run["eval_every"];
  m.run.eval_episodes = run["eval_episodes"];
  m.run.log_every = run["log_every"];
  m.run.init_from = run["init_from"].get<std::string>();

  if (raw.contains("sweep") && !raw["sweep"].is_null()) {
    ValidateSweep(raw["sweep"], &errors);
    m.sweep = raw["sweep"];
  }
  ThrowIfAny(std::move(errors));
  return m;
}

void SetPath(Json& raw, const std::string& path, const Json& value) {
  CheckPath(path);
  const auto parts = SplitPath(path);
  Json* node = &raw;
  for (size_t i = 0; i < parts.size(); ++i) {
    const std::string& part = parts[i];
    const bool last = i + 1 == parts.size();
    if (node->is_array()) {
      size_t index = 0;
      if (IsIndex(part)) {
        index = part.size() > 9 ? node->size() : std::stoul(part);  // no overflow: long ones are past the end
      } else {
        // Address list entries by plugin name, e.g. wrappers.her.k.
        bool found = false;
        for (size_t j = 0; j < node->size(); ++j) {
          const Json& e = (*node)[j];
          const bool match = (e.is_object() && e.value("name", "") == part) || (e.is_string() && e == part);
          if (match) {
            if (e.is_string()) (*node)[j] = Json{{"name", e}};
            index = j;
            found = true;
            break;
          }
        }
        if (!found) throw UserError("'" + path + "': no entry named '" + part + "' in the list");
      }
      if (index >= node->size()) {
        throw UserError(fmt::format("'{}': index {} is past the end of a list of {}", path, index, node->size()));
      }
      node = &(*node)[index];
    } else {
      if (node->is_string() && i > 0) *node = Json{{"name", *node}};  // plugin shorthand
      if (node->is_null()) *node = Json::object();
      if (!node->is_object()) throw UserError("'" + path + "': '" + parts[i - 1] + "' is not an object");
      node = &(*node)[part];
    }
    if (last) *node = value;
  }
}

void ApplySet(Json& raw, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw UserError("--set expects path=value (e.g. --set algorithm.options=4), got '" + assignment + "'");
  }
  const std::string path = assignment.substr(0, eq);
  const std::string text = assignment.substr(eq + 1);
  // Bare words are strings (--set env.name=FetchPush); damaged JSON (an overflowing number, a
  // repeated key) is an error, not a word.
  const std::optional<Json> value = ParseJsonIfJson(text, "'" + path + "' value", path);
  SetPath(raw, path, value ? *value : Json(text));
}

std::vector<SweepCell> ExpandSweep(const Json& raw) {
  const Manifest base = ResolveManifest(raw);  // validates the sweep block too
  Json plain = raw;
  plain.erase("sweep");
  struct Partial {
    std::string id;
    Json assignments;
  };
  std::vector<Partial> cells = {{"", Json::object()}};
  if (base.sweep.contains("variants")) {
    std::vector<Partial> next;
    for (const auto& v : base.sweep["variants"]) next.push_back({v["label"].get<std::string>(), v["set"]});
    cells = next;
  }
  if (base.sweep.contains("grid")) {
    // Label grid values by their last path component unless two paths share it.
    std::map<std::string, int> last_counts;
    for (const auto& [path, values] : base.sweep["grid"].items()) ++last_counts[SplitPath(path).back()];
    for (const auto& [path, values] : base.sweep["grid"].items()) {
      const std::string label = last_counts[SplitPath(path).back()] > 1 ? path : SplitPath(path).back();
      std::vector<Partial> next;
      for (const auto& cell : cells) {
        for (const auto& value : values) {
          Partial p = cell;
          p.assignments[path] = value;
          p.id += (p.id.empty() ? "" : "__") + label + "=" + ValueLabel(value);
          next.push_back(p);
        }
      }
      cells = next;
    }
  }
  // Ids name folders: check them all before any cell is resolved.
  std::map<std::string, std::string> ids;  // lowercased id -> id
  for (const auto& cell : cells) {
    const std::string id = cell.id.empty() ? "default" : cell.id;
    if (id.size() > kMaxCellIdLength) {
      throw UserError(fmt::format("sweep cell '{}...': the id is {} characters long and names a folder, so at most {}; "
                                  "shorten its label or grid values",
                                  id.substr(0, 40), id.size(), kMaxCellIdLength));
    }
    for (const std::string& reserved : kReservedCellIds) {
      if (Lowercase(id) == reserved) {
        throw UserError("sweep cell '" + id + "': the id names a file of the sweep folder itself; choose another label");
      }
    }
    const auto [previous, fresh] = ids.emplace(Lowercase(id), id);
    if (!fresh) {
      throw UserError("sweep: cells '" + previous->second + "' and '" + id +
                      "' would share one folder (ids are compared ignoring case, and characters other than letters, "
                      "digits, '.', '-', '_' in values become '_'); make their labels or values differ");
    }
  }
  std::vector<SweepCell> out;
  for (const auto& cell : cells) {
    SweepCell c;
    c.id = cell.id.empty() ? "default" : cell.id;
    c.assignments = cell.assignments;
    c.raw = plain;
    for (const auto& [path, value] : cell.assignments.items()) {
      try {
        SetPath(c.raw, path, value);
      } catch (const UserError& e) {
        throw UserError("sweep cell '" + c.id + "': " + e.what());
      }
    }
    try {
      ResolveManifest(c.raw);
    } catch (const UserError& e) {
      throw UserError("sweep cell '" + c.id + "': " + e.what());
    }
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace optionher
