// The plugin registry.
//
// Every plugin kind is an interface class that declares `static constexpr const char* kKind` and
// a `Factory` type. A plugin registers itself with one line in its own source file:
//
//   OPTIONHER_REGISTER(GoalEnv, {"env", "FetchPush", "push a block to a goal", Schema()}, Make);
//
// Factories live in a function-local static map (no static-initialisation-order trouble), and
// every plugin source is linked as a CMake OBJECT library so no registration is dropped.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/errors.h"
#include "core/params.h"

namespace optionher {

struct PluginInfo {
  std::string kind;         // "env", "algorithm", "wrapper", "relabel", "executor", ...
  std::string name;         // what a manifest writes
  std::string description;  // one line
  Schema schema;
  // Names of plugins of the same kind that must not appear together with this one in a manifest.
  // The check is symmetric: A and B conflict when either names the other.
  std::vector<std::string> conflicts = {};
  // Algorithms: how many hindsight wrappers the learner drives through core/hindsight_pipeline.h
  // (-1: any number, 0: none). `validate` rejects a manifest with more.
  int max_wrappers = -1;
  // Groups of mutually exclusive plugins of the same kind: two plugins sharing a group cannot be
  // combined. A new plugin joins a group (e.g. "goal_relabelling", which `her` and `2her` are in)
  // to conflict with its members without editing them.
  std::vector<std::string> conflict_groups = {};
  // Parameter overrides that make the plugin small and fast enough for the conformance suites
  // (e.g. a short horizon and one epoch for a learner); checked against `schema` at registration.
  Json test_params = Json::object();

  // Chainable setters for the optional fields, so a registration reads the same whatever their
  // order in the struct: PluginInfo{"wrapper", "x", "...", Schema()}.WithConflictGroups({"g"}).
  PluginInfo WithConflictGroups(std::vector<std::string> groups) const;
  PluginInfo WithTestParams(Json params) const;
  PluginInfo WithMaxWrappers(int count) const;
};

// Why two plugins of one kind cannot appear in one manifest, or "" when they can: the same plugin
// twice, either declaring a conflict with the other, or a shared conflict group.
std::string ConflictReason(const PluginInfo& a, const PluginInfo& b);

// Kind-independent view of every registered plugin (what `optionher list` prints).
class Catalogue {
 public:
  static Catalogue& Get();
  void Add(const PluginInfo* info);
  std::vector<const PluginInfo*> List(const std::string& kind = "") const;
  std::vector<std::string> Kinds() const;
  std::vector<std::string> Names(const std::string& kind) const;
  // Throws UserError ("unknown env 'X' ... known: ... Did you mean ...?") when absent.
  const PluginInfo& Find(const std::string& kind, const std::string& name) const;
  // What a run that does not record parameter `key` of plugin (kind, name) ran with: the run was
  // made before the parameter existed (see ValueWhenUnrecorded). `recorded` gives the run's
  // recorded value of another parameter of that plugin, nullopt where it has none. nullopt when
  // the plugin or the parameter is not registered in this binary.
  std::optional<Json> UnrecordedValue(const std::string& kind, const std::string& name, const std::string& key,
                                      const std::function<std::optional<Json>(const std::string&)>& recorded) const;

 private:
  std::vector<const PluginInfo*> entries_;
};

// Throws std::logic_error unless `info.test_params` is an object the schema accepts.
void CheckTestParams(const PluginInfo& info);

template <class Interface>
class Registry {
 public:
  using Factory = typename Interface::Factory;
  struct Entry {
    PluginInfo info;
    Factory factory;
  };

  static Registry& Get() {
    static Registry registry;
    return registry;
  }

  // Throws std::logic_error on a duplicate name, an inconsistent schema or test parameters the
  // schema refuses (a programming error).
  void Add(PluginInfo info, Factory factory) {
    if (info.kind != Interface::kKind) {
      throw std::logic_error("plugin '" + info.name + "' registered as kind '" + info.kind +
                             "' in the '" + Interface::kKind + "' registry");
    }
    if (entries_.count(info.name)) {
      throw std::logic_error(std::string("duplicate ") + Interface::kKind + " plugin name '" + info.name + "'");
    }
    CheckSchema(info.schema, info.kind + " '" + info.name + "'");
    CheckTestParams(info);
    auto entry = std::make_unique<Entry>(Entry{std::move(info), std::move(factory)});
    Catalogue::Get().Add(&entry->info);
    entries_.emplace(entry->info.name, std::move(entry));
  }

  const Entry& Find(const std::string& name) const {
    const auto it = entries_.find(name);
    if (it == entries_.end()) Catalogue::Get().Find(Interface::kKind, name);  // throws the message
    return *it->second;
  }

  std::vector<std::string> Names() const {
    std::vector<std::string> names;
    for (const auto& [name, entry] : entries_) names.push_back(name);
    return names;
  }

 private:
  std::map<std::string, std::unique_ptr<Entry>> entries_;
};

template <class Interface>
struct Registrar {
  Registrar(PluginInfo info, typename Interface::Factory factory) {
    Registry<Interface>::Get().Add(std::move(info), std::move(factory));
  }
};

}  // namespace optionher

#define OPTIONHER_CONCAT_INNER(a, b) a##b
#define OPTIONHER_CONCAT(a, b) OPTIONHER_CONCAT_INNER(a, b)
#define OPTIONHER_REGISTER(Interface, ...)                                        \
  static const ::optionher::Registrar<Interface> OPTIONHER_CONCAT(optionher_registrar_, \
                                                                  __COUNTER__)(__VA_ARGS__)
