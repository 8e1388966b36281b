// One writer per folder: an exclusive flock on a lock file inside it, held for the lock object's
// lifetime. The kernel drops it when the holding process ends however it ends (a crash, SIGKILL),
// so a stale lock never blocks anyone. The file records who holds it ("process 123 on host h:
// optionher run ..."), which is what another process is told when it is refused.
#pragma once

#include <string>

namespace optionher {

class FolderLock {
 public:
  // Locks `lock_path` (creating it). When it is held, throws UserError "<subject> is in use by
  // <holder>; <advice>". `inherited` keeps the descriptor open across exec, so that the processes
  // this one starts hold the lock too (a sweep's runs); otherwise it is close-on-exec.
  FolderLock(const std::string& lock_path, const std::string& holder, const std::string& subject,
             const std::string& advice, bool inherited = false);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

  // "process <pid> on host <host>: <what>", as recorded in a lock file.
  static std::string Describe(const std::string& what);

 private:
  int fd_ = -1;
};

}  // namespace optionher
