// An exclusive lock on a sweep folder, so that two sweeps never run the same cells at once.
//
// The lock file's descriptor is deliberately inherited by the runs a sweep starts (it is not
// close-on-exec): a sweep that is killed outright leaves its runs going, and its folder stays
// locked until the last of them ends. A run started by hand into one of the sweep's cells takes
// the same lock (core/runner.h), so it never works beside the sweep either.
#pragma once

#include <string>

#include "core/folder_lock.h"

namespace optionher {

class SweepLock {
 public:
  // Locks `dir`/sweep.lock (creating it); throws UserError, naming the holder, when it is held.
  explicit SweepLock(const std::string& dir);

 private:
  FolderLock lock_;
};

}  // namespace optionher
