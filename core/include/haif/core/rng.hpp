#pragma once
// Random number generation. Two families, never mixed:
// - LegacyRandomState reproduces numpy's legacy RandomState as old gym seeded it, bit for bit, so
//   that our maze for seed s is the reference's maze for seed s (REFERENCE.md §8).
// - Rng is the project's own fast generator for everything else (behaviour policies, baselines,
//   splits). Each consumer owns one, seeded from (base seed, stream id) through derive_seed().
#include <cstdint>
#include <vector>

namespace haif {

// MT19937 with numpy's seeding routines (init_genrand and init_by_array).
class Mt19937 {
 public:
  explicit Mt19937(std::uint32_t seed = 5489u) { seed_scalar(seed); }
  void seed_scalar(std::uint32_t seed);
  void seed_by_array(const std::vector<std::uint32_t>& key);
  std::uint32_t next_u32();

 private:
  void refill();
  std::uint32_t state_[624];
  int position_ = 624;
};

// The key words old gym derives from a seed: the 32-bit little-endian words of the first 8 bytes
// of SHA-512(decimal string of seed), lowest first, trailing zero words dropped.
std::vector<std::uint32_t> gym_seed_words(std::uint64_t seed);

class LegacyRandomState {
 public:
  // As `gym.utils.seeding.np_random(seed)` builds it.
  static LegacyRandomState from_gym_seed(std::uint64_t seed);

  // numpy `RandomState.randint(lo, hi)` for a scalar: masked rejection sampling, hi exclusive.
  std::int64_t randint(std::int64_t lo, std::int64_t hi);

 private:
  Mt19937 mt_;
};

// SplitMix64 of (base, stream): independent, reproducible sub-seeds.
std::uint64_t derive_seed(std::uint64_t base, std::uint64_t stream);

// xoshiro256** seeded through SplitMix64: fast, deterministic on every platform (unlike the
// standard library's distributions, whose algorithms are implementation-defined).
class Rng {
 public:
  explicit Rng(std::uint64_t seed = 0);
  std::uint64_t next_u64();
  // Uniform integer in [lo, hi] (inclusive), unbiased.
  std::int64_t uniform_int(std::int64_t lo, std::int64_t hi);
  // Uniform double in [0, 1).
  double uniform();
  bool bernoulli(double p) { return uniform() < p; }
  // Standard normal by Box-Muller.
  double normal();

  // The whole state (6 words), so that a checkpointed stream resumes draw for draw; restoring
  // throws UsageError for another word count.
  std::vector<std::uint64_t> state() const;
  void restore(const std::vector<std::uint64_t>& words);

 private:
  std::uint64_t s_[4];
  bool has_spare_ = false;
  double spare_ = 0.0;
};

}  // namespace haif
