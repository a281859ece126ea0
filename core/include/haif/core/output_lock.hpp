#pragma once
// One writer per output folder: the long commands (eval, collect, train, run, sweep run) hold an
// exclusive flock on DIR/haif.lock while they write DIR. The kernel releases it when the process
// dies, however it dies, so a killed run never leaves a stale lock; a second process is refused
// at once with the holder's pid instead of interleaving its records with the first's.
#include <string>

namespace haif {

class OutputLock {
 public:
  // Creates `dir` (and its parents) when missing, then takes the lock. Throws Error
  // "<dir> is being written by another haif process (pid N); ..." when another process holds it.
  explicit OutputLock(const std::string& dir);
  ~OutputLock();
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;

  static std::string file_name() { return "haif.lock"; }

 private:
  int fd_ = -1;
};

}  // namespace haif
