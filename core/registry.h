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
  std::vector<std::string> conflicts = {};
  // Algorithms: how many hindsight wrappers the learner drives through core/hindsight_pipeline.h
  // (-1: any number, 0: none). `validate` rejects a manifest with more.
  int max_wrappers = -1;
};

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

 private:
  std::vector<const PluginInfo*> entries_;
};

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

  // Throws std::logic_error on a duplicate name or an inconsistent schema (a programming error).
  void Add(PluginInfo info, Factory factory) {
    if (info.kind != Interface::kKind) {
      throw std::logic_error("plugin '" + info.name + "' registered as kind '" + info.kind +
                             "' in the '" + Interface::kKind + "' registry");
    }
    if (entries_.count(info.name)) {
      throw std::logic_error(std::string("duplicate ") + Interface::kKind + " plugin name '" + info.name + "'");
    }
    CheckSchema(info.schema, info.kind + " '" + info.name + "'");
    auto entry = std::make_unique<Entry>(Entry{std::move(info), std::move(factory)});
    Catalogue::Get().Add(&entry->info);
    entries_.emplace(entry->info.name, std::move(entry));
  }

  const Entry& Find(const std::string& name) const {
    const auto it = entries_.find(name);
    if (it == entries_.end()) Catalogue::Get().Find(Interface::kKind, name);  // throws the message
    return *it->second;
  }

  bool Contains(const std::string& name) const { return entries_.count(name) > 0; }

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
