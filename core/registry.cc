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

const PluginInfo& Catalogue::Find(const std::string& kind, const std::string& name) const {
  for (const auto* e : entries_) {
    if (e->kind == kind && e->name == name) return *e;
  }
  const auto names = Names(kind);
  throw UserError("unknown " + kind + " '" + name + "'." + DidYouMean(name, names) + " Known " + kind +
                  " plugins: " + JoinNames(names) + ".");
}

}  // namespace optionher
