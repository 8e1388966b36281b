#include "plugins/sweep/sweep_lock.h"

namespace optionher {

SweepLock::SweepLock(const std::string& dir)
    : lock_(dir + "/sweep.lock", FolderLock::Describe("optionher sweep --out " + dir), "sweep folder '" + dir + "'",
            "wait for that process (or the runs it started) to end, or use another --out", /*inherited=*/true) {}

}  // namespace optionher
