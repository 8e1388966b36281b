#include "core/provenance.h"

#include <unistd.h>

#include "core/blas_check.h"

namespace optionher {

extern const char* const kCodeVersion;  // generated: code_version.cc

std::string CodeVersion() { return kCodeVersion; }

nlohmann::json Provenance() {
  char host[256] = {0};
  ::gethostname(host, sizeof host - 1);
  return {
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
}

}  // namespace optionher
