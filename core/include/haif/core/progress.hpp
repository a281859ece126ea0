#pragma once
// A progress bar for long loops: rate and ETA on stderr, redrawn in place on a terminal and
// printed as occasional plain lines in logs. Safe to advance from several threads.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <mutex>
#include <string>

namespace haif {

class ProgressBar {
 public:
  ProgressBar(std::string label, std::uint64_t total, bool enabled = true);
  ~ProgressBar();
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  void advance(std::uint64_t count = 1);
  // Draws the final state once; called by the destructor if not called before.
  void finish();

  std::uint64_t done() const { return done_.load(); }

 private:
  void draw(bool final_draw);

  std::string label_;
  std::uint64_t total_;
  bool enabled_;
  bool terminal_;
  bool finished_ = false;
  std::atomic<std::uint64_t> done_{0};
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_;
  std::mutex mutex_;
};

// "1h02m", "3m05s", "12.3s".
std::string format_duration(double seconds);

}  // namespace haif
