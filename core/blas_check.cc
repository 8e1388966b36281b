#include "core/blas_check.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

namespace optionher {

std::string LoadedBlasLibrary() {
  // /proc/self/maps lists every mapped file; the BLAS is libblas.so* or libopenblas*.
  std::ifstream maps("/proc/self/maps");
  std::string line;
  while (std::getline(maps, line)) {
    const auto slash = line.find('/');
    if (slash == std::string::npos) continue;
    const std::string path = line.substr(slash);
    const std::string file = std::filesystem::path(path).filename().string();
    if (file.rfind("libblas.so", 0) == 0 || file.rfind("libopenblas", 0) == 0) {
      std::error_code ec;
      const auto real = std::filesystem::canonical(path, ec);
      return ec ? path : real.string();
    }
  }
  return "";
}

bool BlasIsOpenBlas() {
  const std::string blas = LoadedBlasLibrary();
  return blas.empty() || blas.find("openblas") != std::string::npos;
}

void WarnIfSlowBlas() {
  if (BlasIsOpenBlas()) return;
  std::fprintf(stderr,
               "warning: LibTorch is using the reference BLAS (%s), about 18x slower than OpenBLAS.\n"
               "         Install it with: apt-get install libopenblas0-pthread (scripts/setup does this).\n",
               LoadedBlasLibrary().c_str());
}

}  // namespace optionher
