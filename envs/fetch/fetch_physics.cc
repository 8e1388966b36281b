#include "envs/fetch/fetch_physics.h"

#include <map>
#include <stdexcept>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "core/errors.h"

namespace optionher::fetch {

namespace {

// Function-local, so registrars in other files may run in any order.
std::map<std::string, FetchEngineFactory>& Engines() {
  static std::map<std::string, FetchEngineFactory> engines;
  return engines;
}

}  // namespace

FetchEngineRegistrar::FetchEngineRegistrar(const std::string& name, FetchEngineFactory factory) {
  if (!Engines().emplace(name, std::move(factory)).second) {
    throw std::logic_error("duplicate Fetch engine '" + name + "'");
  }
}

std::unique_ptr<FetchEngine> MakeFetchEngine(const std::string& name, const FetchTask& task,
                                             const FetchSettings& settings) {
  const auto it = Engines().find(name);
  if (it == Engines().end()) {
    throw UserError(fmt::format("{}: unknown engine '{}' (known: {})", task.name, name,
                                fmt::join(FetchEngineNames(), ", ")));
  }
  return it->second(task, settings);
}

std::vector<std::string> FetchEngineNames() {
  std::vector<std::string> names;
  for (const auto& [name, factory] : Engines()) names.push_back(name);
  return names;
}

}  // namespace optionher::fetch
