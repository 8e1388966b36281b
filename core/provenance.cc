#include "core/provenance.h"

#include <unistd.h>

#include "core/blas_check.h"

namespace optionher {

extern const char* const kCodeVersion;  // generated: code_version.cc

std::string CodeVersion() { return kCodeVersion; }

namespace {

struct ContributedLibrary {
  std::string name;
  std::string (*version)();
};

// Function-local, so registrars in other files may run in any order.
std::vector<ContributedLibrary>& ContributedLibraries() {
  static std::vector<ContributedLibrary> libraries;
  return libraries;
}

}  // namespace

ProvenanceLibrary::ProvenanceLibrary(std::string name, std::string (*version)()) {
  ContributedLibraries().push_back({std::move(name), version});
}

nlohmann::json Provenance() {
  char host[256] = {0};
  ::gethostname(host, sizeof host - 1);
  nlohmann::json provenance = {
      {"code_version", CodeVersion()},
      {"libraries",
       {{"libtorch", OPTIONHER_TORCH_VERSION},
        {"bullet", OPTIONHER_BULLET_VERSION},
        {"eigen", OPTIONHER_EIGEN_VERSION},
        {"nlohmann_json", OPTIONHER_JSON_VERSION},
        {"fmt", OPTIONHER_FMT_VERSION},
        {"boost", OPTIONHER_BOOST_VERSION}}},
      {"blas", LoadedBlasLibrary()},
      {"host", host},
  };
  for (const ContributedLibrary& library : ContributedLibraries()) {
    provenance["libraries"][library.name] = library.version();
  }
  return provenance;
}

}  // namespace optionher
