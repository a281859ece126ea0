#include "haif/vector_env/thread_pool.hpp"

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

namespace haif::vector_env {
namespace {

// Long enough to bridge the Python side of a step loop (a few us), short enough that a pool left
// idle goes to sleep at once on a human scale.
constexpr auto kSpinTime = std::chrono::microseconds(200);
constexpr int kPauseSpins = 2000;  // ~10-50 us of pause instructions before yielding
constexpr int kMaxThreads = 32;  // one bit of the claims word per block
// Blocks per thread: enough that a thread on a faster core (on a VM the two "cores" differed by
// 30 % in speed) can take the end of a slower one's share, few enough that most envs stay on
// their core.
constexpr int kBlocksPerThread = 4;
// Each epoch starts with kTrialJobs jobs each way; long enough to average out a preemption,
// short enough that trying the slower way costs ~3 % of the epoch at worst. The first
// kWarmupJobs of the parallel trial are not timed: they wake workers that slept through the solo
// trial.
constexpr int kEpochJobs = 1024;
constexpr int kTrialJobs = 16;
constexpr int kWarmupJobs = 2;

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

ThreadPool::ThreadPool(int threads) : blocks_per_thread_(std::clamp(32 / std::max(threads, 1), 1, kBlocksPerThread)) {
  if (threads < 1 || threads > kMaxThreads) {
    throw UsageError("num_threads: expected 1.." + std::to_string(kMaxThreads) + ", got " + std::to_string(threads));
  }
  for (int i = 1; i < threads; ++i) workers_.emplace_back([this, i] { worker_loop(i); });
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

std::uint32_t ThreadPool::owned_mask(int thread) const {
  const int first = thread * blocks_per_thread_;
  if (first >= 32) return 0;
  const std::uint32_t from_first = ~0u << first;
  const int end = first + blocks_per_thread_;
  return end >= 32 ? from_first : from_first & ((1u << end) - 1);
}

void ThreadPool::drain(int preferred) {
  std::uint64_t word = claims_.load(std::memory_order_acquire);
  for (;;) {
    const auto blocks = static_cast<int>(word >> 32);
    const auto claimed = static_cast<std::uint32_t>(word);
    const std::uint32_t all = blocks >= 32 ? ~0u : (1u << blocks) - 1;
    const std::uint32_t free = all & ~claimed;
    if (free == 0) return;
    // Its own blocks first, lowest first; then the highest block left anywhere: the one its
    // owner would come to last.
    const std::uint32_t own = free & owned_mask(preferred);
    const int block = own != 0 ? __builtin_ctz(own) : 31 - __builtin_clz(free);
    if (!claims_.compare_exchange_weak(word, word | (std::uint64_t{1} << block), std::memory_order_acq_rel,
                                       std::memory_order_acquire)) {
      continue;  // word now holds the current claims
    }
    const int begin = block * block_;
    try {
      if (begin < count_) (*job_)(begin, std::min(count_, begin + block_));
    } catch (...) {
      std::lock_guard<std::mutex> lock(error_mutex_);
      if (!error_) error_ = std::current_exception();
    }
    word = claims_.load(std::memory_order_acquire);
  }
}

void ThreadPool::worker_loop(int index) {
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
    drain(index);
    in_flight_.fetch_sub(1, std::memory_order_acq_rel);
  }
}

void ThreadPool::parallel_for(int count, const std::function<void(int, int)>& job) {
  if (workers_.empty() || count < 2) {
    job(0, count);
    return;
  }
  const int phase = epoch_job_;
  epoch_job_ = (epoch_job_ + 1) % kEpochJobs;
  if (phase < kTrialJobs) {
    if (phase == 0) solo_seconds_per_item_ = 0;
    solo_seconds_per_item_ += run_solo(count, job) / count;
  } else if (phase < 2 * kTrialJobs) {
    if (phase == kTrialJobs) parallel_seconds_per_item_ = 0;
    const double seconds = run_parallel(count, job);
    if (phase >= kTrialJobs + kWarmupJobs) parallel_seconds_per_item_ += seconds / count;
    if (phase == 2 * kTrialJobs - 1) {
      const double timed = kTrialJobs - kWarmupJobs;
      parallel_is_faster_ = parallel_seconds_per_item_ / timed < solo_seconds_per_item_ / kTrialJobs;
    }
  } else if (parallel_is_faster_) {
    run_parallel(count, job);
  } else {
    run_solo(count, job);
  }
}

double ThreadPool::run_solo(int count, const std::function<void(int, int)>& job) {
  const auto start = std::chrono::steady_clock::now();
  job(0, count);
  return seconds_since(start);
}

double ThreadPool::run_parallel(int count, const std::function<void(int, int)>& job) {
  const auto start = std::chrono::steady_clock::now();
  job_ = &job;
  count_ = count;
  const int wanted = threads() * blocks_per_thread_;
  block_ = (count + wanted - 1) / wanted;
  error_ = nullptr;
  const int blocks = (count + block_ - 1) / block_;
  claims_.store(static_cast<std::uint64_t>(blocks) << 32, std::memory_order_release);
  {
    // Under the mutex, so that a worker about to sleep either sees the new generation in its
    // wait predicate or is already waiting when notified.
    std::lock_guard<std::mutex> lock(mutex_);
    generation_.fetch_add(1, std::memory_order_release);
  }
  wake_.notify_all();
  drain(0);
  // A worker still in flight holds at most one block; if it shares this core, yielding soon
  // lets it finish.
  for (int spins = 0; in_flight_.load(std::memory_order_acquire) != 0;) {
    if (++spins < 256) {
      HAIF_PAUSE();
    } else {
      std::this_thread::yield();
    }
  }
  if (error_) std::rethrow_exception(error_);
  return seconds_since(start);
}

}  // namespace haif::vector_env
