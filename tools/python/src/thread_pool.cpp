#include "thread_pool.hpp"

#include <algorithm>
#include <chrono>
#include <string>

#include "haif/core/error.hpp"

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#define HAIF_PAUSE() _mm_pause()
#else
#define HAIF_PAUSE() std::this_thread::yield()
#endif

namespace haif::python {
namespace {

// Long enough to bridge the Python side of a step loop (a few us), short enough that a pool left
// idle goes to sleep at once on a human scale.
constexpr auto kSpinTime = std::chrono::microseconds(200);
constexpr int kPauseSpins = 2000;  // ~10-50 us of pause instructions before yielding
constexpr std::uint64_t kIndexMask = 0xFFFFFFFFull;
constexpr int kMinSoloJobs = 64;
constexpr int kMaxSoloJobs = 4096;

}  // namespace

ThreadPool::ThreadPool(int threads) {
  if (threads < 1) throw UsageError("num_threads: expected at least 1, got " + std::to_string(threads));
  for (int i = 1; i < threads; ++i) workers_.emplace_back([this] { worker_loop(); });
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_.store(true, std::memory_order_release);
    generation_.fetch_add(1, std::memory_order_release);
  }
  wake_.notify_all();
  for (auto& worker : workers_) worker.join();
}

void ThreadPool::drain() {
  for (;;) {
    const std::uint64_t ticket = ticket_.fetch_add(1, std::memory_order_acq_rel);
    const std::uint64_t index = ticket & kIndexMask;
    if (index >= (ticket >> 32)) return;
    const int begin = static_cast<int>(index) * block_;
    try {
      (*job_)(begin, std::min(count_, begin + block_));
    } catch (...) {
      std::lock_guard<std::mutex> lock(error_mutex_);
      if (!error_) error_ = std::current_exception();
    }
  }
}

void ThreadPool::worker_loop() {
  std::uint64_t seen = 0;
  for (;;) {
    std::uint64_t generation = generation_.load(std::memory_order_acquire);
    const auto start = std::chrono::steady_clock::now();
    for (int spins = 0; generation == seen; generation = generation_.load(std::memory_order_acquire)) {
      // Pause first; then yield, so that on a busy machine, where this worker may share a core
      // with the caller, the caller gets the core back; sleep when no job came for a while.
      if (++spins < kPauseSpins) {
        HAIF_PAUSE();
        continue;
      }
      std::this_thread::yield();
      if (spins % 64 != 0 || std::chrono::steady_clock::now() - start < kSpinTime) continue;
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [&] { return generation_.load(std::memory_order_acquire) != seen; });
    }
    seen = generation;
    if (stop_.load(std::memory_order_acquire)) return;
    // Counted before claiming: the caller cannot finish (and start another job) while this
    // worker may still hold an item of the current one.
    in_flight_.fetch_add(1, std::memory_order_acq_rel);
    drain();
    in_flight_.fetch_sub(1, std::memory_order_acq_rel);
  }
}

void ThreadPool::parallel_for(int count, const std::function<void(int, int)>& job) {
  if (workers_.empty() || solo_jobs_left_ > 0) {
    if (solo_jobs_left_ > 0) --solo_jobs_left_;
    job(0, count);
    return;
  }
  job_ = &job;
  count_ = count;
  // About four blocks per thread: few enough to keep writers apart, enough to even out a
  // thread that starts late.
  block_ = std::max(1, count / (4 * threads()));
  error_ = nullptr;
  const int blocks = (count + block_ - 1) / block_;
  ticket_.store(static_cast<std::uint64_t>(blocks) << 32, std::memory_order_release);
  {
    // Under the mutex, so that a worker about to sleep either sees the new generation in its
    // wait predicate or is already waiting when notified.
    std::lock_guard<std::mutex> lock(mutex_);
    generation_.fetch_add(1, std::memory_order_release);
  }
  wake_.notify_all();
  const auto start = std::chrono::steady_clock::now();
  drain();
  const auto drained = std::chrono::steady_clock::now();
  // A worker still in flight holds at most one block; if it shares this core, yielding soon
  // lets it finish.
  for (int spins = 0; in_flight_.load(std::memory_order_acquire) != 0;) {
    if (++spins < 256) {
      HAIF_PAUSE();
    } else {
      std::this_thread::yield();
    }
  }
  if (std::chrono::steady_clock::now() - drained > drained - start) {
    solo_jobs_left_ = solo_jobs_next_;
    solo_jobs_next_ = std::min(2 * solo_jobs_next_, kMaxSoloJobs);
  } else {
    solo_jobs_next_ = kMinSoloJobs;
  }
  if (error_) std::rethrow_exception(error_);
}

}  // namespace haif::python
