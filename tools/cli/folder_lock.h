// FolderLock: who may write a bench folder. DIR/bench.lock is flock'ed for as long as the FolderLock lives,
// exclusively by the grid bench (one writer per folder) and shared by `bench --one` (many at once, each
// appending whole lines under results_file.h's own lock). The kernel drops an flock when its holder dies,
// so a lock left by a killed bench is stale by construction and never blocks the next run; the file keeps
// the last holder's pid only to name it in the error.
#pragma once

#include <string>

namespace switchopt {

class FolderLock {
 public:
  enum class Mode { kExclusive, kShared };
  // Throws UsageError (exit 2) naming the holder's pid when the folder is locked in a conflicting mode.
  FolderLock(const std::string& dir, Mode mode);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace switchopt
