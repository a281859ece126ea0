#include "haif/core/output_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <string>
#include <thread>

#include "haif/core/error.hpp"
#include "haif/core/files.hpp"

namespace haif {
namespace {

// The holder writes its pid into the file once it has the lock; it may not have yet.
std::string holder_pid(int fd) {
  char buffer[32] = {};
  const ssize_t n = ::pread(fd, buffer, sizeof buffer - 1, 0);
  if (n <= 0) return "";
  std::string text(buffer, static_cast<std::size_t>(n));
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  return text;
}

}  // namespace

OutputLock::OutputLock(const std::string& dir) {
  ensure_directory(dir);
  const std::string path = dir + "/" + file_name();
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) throw Error(path + ": cannot open the output folder's lock file: " + std::strerror(errno));
  // A holder that has the lock but has not written its pid yet, or is just releasing it, is
  // waited for briefly (well under the second a refusal may take).
  std::string pid;
  for (int attempt = 0; attempt < 20; ++attempt) {
    if (::flock(fd, LOCK_EX | LOCK_NB) == 0) {
      const std::string mine = std::to_string(::getpid()) + "\n";
      if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, mine.data(), mine.size(), 0) != static_cast<ssize_t>(mine.size())) {
        ::close(fd);
        throw Error(path + ": cannot write the lock file: " + std::strerror(errno));
      }
      fd_ = fd;
      return;
    }
    if (errno != EWOULDBLOCK && errno != EINTR) {
      const std::string reason = std::strerror(errno);
      ::close(fd);
      throw Error(path + ": cannot lock the output folder: " + reason);
    }
    pid = holder_pid(fd);
    if (!pid.empty()) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ::close(fd);
  throw Error(dir + " is being written by another haif process (" + (pid.empty() ? std::string("pid unknown") : "pid " + pid) +
              "); wait for it to finish, or stop it, then rerun");
}

OutputLock::~OutputLock() {
  if (fd_ < 0) return;
  // Emptied before it is released, so a finished folder's lock file is the same whoever wrote it.
  // A failure leaves the pid in it, which only a process that finds the lock held ever reads.
  const int truncated = ::ftruncate(fd_, 0);
  (void)truncated;
  ::close(fd_);
}

}  // namespace haif
