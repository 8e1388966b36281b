#include "plugins/sweep/sweep_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

#include "core/atomic_file.h"
#include "core/errors.h"

namespace optionher {

SweepLock::SweepLock(const std::string& dir) {
  const std::string path = dir + "/sweep.lock";
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT, 0644);
  if (fd_ < 0) throw UserError("cannot create '" + path + "': " + std::strerror(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    std::string holder = ReadFile(path);
    while (!holder.empty() && holder.back() == '\n') holder.pop_back();
    ::close(fd_);
    throw UserError("another 'optionher sweep' is working in '" + dir + "'" +
                    (holder.empty() ? std::string() : " (process " + holder + ", or runs it started)") +
                    "; wait for it to end, or use another --out");
  }
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd_, 0) != 0 || ::write(fd_, pid.data(), pid.size()) != static_cast<ssize_t>(pid.size())) {
    const std::string reason = std::strerror(errno);
    ::close(fd_);
    throw UserError("cannot write '" + path + "': " + reason);
  }
}

SweepLock::~SweepLock() { ::close(fd_); }

}  // namespace optionher
