#pragma once
// A persistent pool for the vector env's step: a step of 16..64 environments takes 5..50 us, so
// waking threads through a condition variable every step (tens of us on a VM) would cost more
// than the work. Workers spin on a generation counter for a while after each job and only then
// sleep, so that back-to-back steps are handed over in well under a microsecond while an idle
// pool (a learner between rollouts) costs no CPU.
//
// A job is cut into a few blocks per thread, and each thread first claims the blocks of its own
// share: env i is stepped by the same core step after step, so its state and its rows of the
// output stay in that core's cache (with blocks handed out first come, first served, they
// moved between the two cores every step, and 2 threads made ~1.2x one). A thread done with its
// share takes the last blocks of another's, so a faster core does more, and a worker the OS has
// not scheduled (a busy machine) delays nothing: the caller takes its blocks.
//
// A worker preempted while it holds a block still stalls the caller, for up to an OS time
// slice. So whether the workers help at all is measured, not assumed: every epoch of jobs starts
// with a few on the caller alone and a few with the workers, timed per item, and the rest of the
// epoch runs the faster way. On a quiet machine that is the workers; on one busy with other
// work, often the caller alone, and then the workers go to sleep. (A rule that reacted to single
// stalls misfired on a quiet 2-core machine: a worker asleep after a solo run stalls its first
// job back, so the pool stayed solo almost all the time.)
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace haif::vector_env {

class ThreadPool {
 public:
  // `threads` counts the caller, which works on the job too: 1 starts no thread. At most 32.
  explicit ThreadPool(int threads);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int threads() const { return static_cast<int>(workers_.size()) + 1; }
  // Calls job(begin, end) on blocks covering [0, count) and returns when all calls are done;
  // rethrows the first exception a call threw.
  void parallel_for(int count, const std::function<void(int, int)>& job);

 private:
  void worker_loop(int index);
  // Runs blocks of the current job, those of thread `preferred`'s share first, until none is left.
  void drain(int preferred);
  std::uint32_t owned_mask(int thread) const;
  // Runs job on the caller alone, or with the workers; returns the seconds it took.
  double run_solo(int count, const std::function<void(int, int)>& job);
  double run_parallel(int count, const std::function<void(int, int)>& job);

  const int blocks_per_thread_;
  std::vector<std::thread> workers_;
  std::atomic<std::uint64_t> generation_{0};
  // The job's block count (high 32 bits) and a mask of its claimed blocks (low 32 bits) in one
  // word, so that a worker waking late claims a block of the same job whose count it read.
  std::atomic<std::uint64_t> claims_{0};
  std::atomic<int> in_flight_{0};  // workers between their first claim and their last item
  const std::function<void(int, int)>* job_ = nullptr;
  int count_ = 0;
  int block_ = 1;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::atomic<bool> stop_{false};

  int epoch_job_ = 0;  // jobs into the current epoch
  double solo_seconds_per_item_ = 0;
  double parallel_seconds_per_item_ = 0;
  bool parallel_is_faster_ = true;  // the verdict of the epoch's trial
  std::mutex error_mutex_;
  std::exception_ptr error_;
};

}  // namespace haif::vector_env
