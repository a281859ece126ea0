#pragma once
// A persistent pool for the vector env's step: a step of 16..64 environments takes 5..50 us, so
// waking threads through a condition variable every step (tens of us on a VM) would cost more
// than the work. Workers spin on a generation counter for a while after each job and only then
// sleep, so that back-to-back steps are handed over in well under a microsecond while an idle
// pool (a learner between rollouts) costs no CPU. Items are claimed in blocks from a shared
// counter, so a worker that the OS has not scheduled (a busy machine) delays nothing: the caller
// takes the blocks it does not. Blocks, not single items, so that two threads rarely write the
// same cache line of the output arrays. A worker preempted while it holds a block still stalls
// the caller, for up to an OS time slice; when such a stall costs more than the job itself, the
// pool runs the next jobs on the caller alone (twice as many after each stall, from 64 to 4096)
// before it tries its workers again, so that on a machine busy with other work more threads do
// not make a step slower than one thread.
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace haif::python {

class ThreadPool {
 public:
  // `threads` counts the caller, which works on the job too: 1 starts no thread.
  explicit ThreadPool(int threads);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int threads() const { return static_cast<int>(workers_.size()) + 1; }
  // Calls job(begin, end) on blocks covering [0, count) and returns when all calls are done;
  // rethrows the first exception a call threw.
  void parallel_for(int count, const std::function<void(int, int)>& job);

 private:
  void worker_loop();
  void drain();

  std::vector<std::thread> workers_;
  std::atomic<std::uint64_t> generation_{0};
  // The job's block count (high 32 bits) and next unclaimed block (low 32 bits) in one word, so
  // that a worker waking late reads the count of the same job it claims from.
  std::atomic<std::uint64_t> ticket_{0};
  std::atomic<int> in_flight_{0};  // workers between their first claim and their last item
  const std::function<void(int, int)>* job_ = nullptr;
  int count_ = 0;
  int block_ = 1;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::atomic<bool> stop_{false};
  int solo_jobs_left_ = 0;  // jobs to run on the caller alone after a stall
  int solo_jobs_next_ = 64;  // the length of the next such run (kMinSoloJobs)
  std::mutex error_mutex_;
  std::exception_ptr error_;
};

}  // namespace haif::python
