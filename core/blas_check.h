// LibTorch on Debian uses whatever libblas.so.3 the alternatives system points to. Without
// OpenBLAS that is the reference BLAS, about 18× slower for our MLPs: warn at start-up.
#pragma once

#include <string>

namespace optionher {

// The resolved path of the BLAS library mapped into this process ("" if none is loaded).
std::string LoadedBlasLibrary();

// True when the loaded BLAS is OpenBLAS (or no BLAS is loaded at all).
bool BlasIsOpenBlas();

// Prints a warning with the fix to stderr when the BLAS in use is not OpenBLAS.
void WarnIfSlowBlas();

}  // namespace optionher
