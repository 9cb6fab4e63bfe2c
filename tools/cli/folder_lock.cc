#include "tools/cli/folder_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

#include "tools/cli/flags.h"

namespace switchopt {
namespace {

std::string ReadHolder(int fd) {
  char buf[32] = {};
  const ssize_t n = pread(fd, buf, sizeof buf - 1, 0);
  std::string pid = n > 0 ? std::string(buf, static_cast<size_t>(n)) : "";
  while (!pid.empty() && (pid.back() == '\n' || pid.back() == ' ')) pid.pop_back();
  return pid.empty() ? "unknown" : pid;
}

}  // namespace

FolderLock::FolderLock(const std::string& dir, Mode mode) {
  const std::string path = dir + "/bench.lock";
  fd_ = open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::runtime_error("cannot open '" + path + "': " + std::strerror(errno));
  const bool exclusive = mode == Mode::kExclusive;
  if (flock(fd_, (exclusive ? LOCK_EX : LOCK_SH) | LOCK_NB) != 0) {
    const std::string holder = ReadHolder(fd_);
    close(fd_);
    fd_ = -1;
    throw UsageError(dir + " is being written by another bench (pid " + holder + ", " +
                     (exclusive ? "a grid bench or bench --one" : "a grid bench") +
                     "); one grid bench per folder: wait for it or use another --out");
  }
  if (exclusive) {  // shared holders leave the pid of the last exclusive one: it is only a hint
    const std::string pid = std::to_string(getpid()) + "\n";
    if (ftruncate(fd_, 0) != 0 || pwrite(fd_, pid.data(), pid.size(), 0) != static_cast<ssize_t>(pid.size())) {
      close(fd_);
      throw std::runtime_error("cannot write '" + path + "': " + std::strerror(errno));
    }
  }
}

FolderLock::~FolderLock() {
  if (fd_ >= 0) close(fd_);  // releases the flock
}

}  // namespace switchopt
