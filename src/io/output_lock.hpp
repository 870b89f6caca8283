#pragma once
// One run per output folder: a run holds an exclusive lock on `<dir>/.cloglb.lock` for its whole
// life, and a second run given the same folder stops (IoError, exit 5) naming the process that
// holds it, instead of mixing its files with the first one's. The lock is the kernel's (flock), so
// it goes with the process however it ends: no stale lock after a crash or a kill -9. The file
// stays (removing it would let two later runs lock two different files of one name).
#include <string>

namespace cloglb::io {

class OutputLock {
 public:
  // Throws IoError when another process holds the folder or the lock file cannot be made.
  explicit OutputLock(const std::string& directory);
  ~OutputLock();
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace cloglb::io
