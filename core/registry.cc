#include "core/registry.h"

#include <algorithm>
#include <set>

#include "core/suggest.h"

namespace optionher {

Catalogue& Catalogue::Get() {
  static Catalogue catalogue;
  return catalogue;
}

void Catalogue::Add(const PluginInfo* info) { entries_.push_back(info); }

std::vector<const PluginInfo*> Catalogue::List(const std::string& kind) const {
  std::vector<const PluginInfo*> out;
  for (const auto* e : entries_) {
    if (kind.empty() || e->kind == kind) out.push_back(e);
  }
  std::sort(out.begin(), out.end(), [](const PluginInfo* a, const PluginInfo* b) {
    return a->kind != b->kind ? a->kind < b->kind : a->name < b->name;
  });
  return out;
}

std::vector<std::string> Catalogue::Kinds() const {
  std::set<std::string> kinds;
  for (const auto* e : entries_) kinds.insert(e->kind);
  return {kinds.begin(), kinds.end()};
}

std::vector<std::string> Catalogue::Names(const std::string& kind) const {
  std::vector<std::string> names;
  for (const auto* e : List(kind)) names.push_back(e->name);
  return names;
}

PluginInfo PluginInfo::WithConflictGroups(std::vector<std::string> groups) const {
  PluginInfo copy = *this;
  copy.conflict_groups = std::move(groups);
  return copy;
}

PluginInfo PluginInfo::WithTestParams(Json params) const {
  PluginInfo copy = *this;
  copy.test_params = std::move(params);
  return copy;
}

PluginInfo PluginInfo::WithMaxWrappers(int count) const {
  PluginInfo copy = *this;
  copy.max_wrappers = count;
  return copy;
}

std::string ConflictReason(const PluginInfo& a, const PluginInfo& b) {
  if (a.name == b.name) return "'" + a.name + "' is listed twice";
  for (const auto& group : a.conflict_groups) {
    if (std::find(b.conflict_groups.begin(), b.conflict_groups.end(), group) != b.conflict_groups.end()) {
      return "'" + a.name + "' and '" + b.name + "' are both in the conflict group '" + group + "'";
    }
  }
  if (std::find(a.conflicts.begin(), a.conflicts.end(), b.name) != a.conflicts.end()) {
    return "'" + a.name + "' declares a conflict with '" + b.name + "'";
  }
  if (std::find(b.conflicts.begin(), b.conflicts.end(), a.name) != b.conflicts.end()) {
    return "'" + b.name + "' declares a conflict with '" + a.name + "'";
  }
  return "";
}

void CheckTestParams(const PluginInfo& info) {
  const std::string owner = info.kind + " '" + info.name + "'";
  if (!info.test_params.is_object()) throw std::logic_error(owner + ": test_params must be a JSON object");
  try {
    ResolveParams(info.schema, info.test_params, "test_params", {});
  } catch (const UserError& e) {
    throw std::logic_error(owner + ": " + e.what());
  }
}

const PluginInfo& Catalogue::Find(const std::string& kind, const std::string& name) const {
  for (const auto* e : entries_) {
    if (e->kind == kind && e->name == name) return *e;
  }
  const auto names = Names(kind);
  throw UserError("unknown " + kind + " '" + name + "'." + DidYouMean(name, names) + " Known " + kind +
                  " plugins: " + JoinNames(names) + ".");
}

std::optional<Json> Catalogue::UnrecordedValue(
    const std::string& kind, const std::string& name, const std::string& key,
    const std::function<std::optional<Json>(const std::string&)>& recorded) const {
  const auto info = std::find_if(entries_.begin(), entries_.end(),
                                 [&](const PluginInfo* e) { return e->kind == kind && e->name == name; });
  if (info == entries_.end()) return std::nullopt;
  const Schema& schema = (*info)->schema;
  const auto named = [&](const std::string& param) {
    return std::find_if(schema.begin(), schema.end(), [&](const ParamSpec& spec) { return spec.name == param; });
  };
  const auto spec = named(key);
  if (spec == schema.end()) return std::nullopt;
  // A conditional legacy value reads the run's value of the parameter it names: recorded, else
  // that parameter's own fallback (CheckSchema made sure it is declared).
  std::optional<Json> sibling;
  if (!spec->legacy_when.empty()) {
    sibling = recorded(spec->legacy_when);
    if (!sibling) sibling = ValueWhenUnrecorded(*named(spec->legacy_when));
  }
  return ValueWhenUnrecorded(*spec, sibling);
}

}  // namespace optionher
