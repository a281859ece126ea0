#include "haif/core/rng.hpp"

#include <cmath>
#include <cstring>
#include <string>

#include "haif/core/error.hpp"
#include "haif/core/hash.hpp"

namespace haif {

void Mt19937::seed_scalar(std::uint32_t seed) {
  state_[0] = seed;
  for (int i = 1; i < 624; ++i) {
    state_[i] = 1812433253u * (state_[i - 1] ^ (state_[i - 1] >> 30)) + static_cast<std::uint32_t>(i);
  }
  position_ = 624;
}

void Mt19937::seed_by_array(const std::vector<std::uint32_t>& key) {
  seed_scalar(19650218u);
  const int length = static_cast<int>(key.size());
  int i = 1;
  int j = 0;
  for (int k = (624 > length ? 624 : length); k > 0; --k) {
    state_[i] = (state_[i] ^ ((state_[i - 1] ^ (state_[i - 1] >> 30)) * 1664525u)) + key[j] + static_cast<std::uint32_t>(j);
    ++i;
    ++j;
    if (i >= 624) {
      state_[0] = state_[623];
      i = 1;
    }
    if (j >= length) j = 0;
  }
  for (int k = 623; k > 0; --k) {
    state_[i] = (state_[i] ^ ((state_[i - 1] ^ (state_[i - 1] >> 30)) * 1566083941u)) - static_cast<std::uint32_t>(i);
    ++i;
    if (i >= 624) {
      state_[0] = state_[623];
      i = 1;
    }
  }
  state_[0] = 0x80000000u;
  position_ = 624;
}

void Mt19937::refill() {
  constexpr std::uint32_t kUpper = 0x80000000u, kLower = 0x7fffffffu, kMatrix = 0x9908b0dfu;
  for (int k = 0; k < 624; ++k) {
    const std::uint32_t y = (state_[k] & kUpper) | (state_[(k + 1) % 624] & kLower);
    state_[k] = state_[(k + 397) % 624] ^ (y >> 1) ^ ((y & 1u) ? kMatrix : 0u);
  }
  position_ = 0;
}

std::uint32_t Mt19937::next_u32() {
  if (position_ >= 624) refill();
  std::uint32_t y = state_[position_++];
  y ^= y >> 11;
  y ^= (y << 7) & 0x9d2c5680u;
  y ^= (y << 15) & 0xefc60000u;
  y ^= y >> 18;
  return y;
}

std::vector<std::uint32_t> gym_seed_words(std::uint64_t seed) {
  const auto digest = sha512(std::to_string(seed));
  std::vector<std::uint32_t> words;
  for (int w = 0; w < 2; ++w) {
    std::uint32_t value = 0;
    for (int b = 3; b >= 0; --b) value = (value << 8) | digest[4 * w + b];
    words.push_back(value);
  }
  while (words.size() > 1 && words.back() == 0) words.pop_back();
  return words;
}

LegacyRandomState LegacyRandomState::from_gym_seed(std::uint64_t seed) {
  LegacyRandomState state;
  state.mt_.seed_by_array(gym_seed_words(seed));
  return state;
}

std::int64_t LegacyRandomState::randint(std::int64_t lo, std::int64_t hi) {
  if (hi <= lo) throw Error("randint: empty range [" + std::to_string(lo) + ", " + std::to_string(hi) + ")");
  const std::uint64_t range = static_cast<std::uint64_t>(hi - 1 - lo);
  if (range == 0) return lo;
  if (range > 0xffffffffULL) throw Error("randint: ranges wider than 2^32 are not reference-compatible");
  std::uint32_t mask = static_cast<std::uint32_t>(range);
  mask |= mask >> 1;
  mask |= mask >> 2;
  mask |= mask >> 4;
  mask |= mask >> 8;
  mask |= mask >> 16;
  std::uint32_t value;
  do {
    value = mt_.next_u32() & mask;
  } while (value > range);
  return lo + static_cast<std::int64_t>(value);
}

std::uint64_t derive_seed(std::uint64_t base, std::uint64_t stream) {
  std::uint64_t z = base + 0x9e3779b97f4a7c15ULL * (stream + 1);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

Rng::Rng(std::uint64_t seed) {
  for (int i = 0; i < 4; ++i) s_[i] = derive_seed(seed, static_cast<std::uint64_t>(i));
}

std::vector<std::uint64_t> Rng::state() const {
  std::uint64_t spare_bits = 0;
  std::memcpy(&spare_bits, &spare_, sizeof spare_bits);
  return {s_[0], s_[1], s_[2], s_[3], has_spare_ ? 1u : 0u, spare_bits};
}

void Rng::restore(const std::vector<std::uint64_t>& words) {
  if (words.size() != 6) throw UsageError("Rng state: expected 6 words, got " + std::to_string(words.size()));
  for (int i = 0; i < 4; ++i) s_[i] = words[static_cast<std::size_t>(i)];
  has_spare_ = words[4] != 0;
  std::memcpy(&spare_, &words[5], sizeof spare_);
}

std::uint64_t Rng::next_u64() {
  const auto rotl = [](std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); };
  const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
  const std::uint64_t t = s_[1] << 17;
  s_[2] ^= s_[0];
  s_[3] ^= s_[1];
  s_[1] ^= s_[2];
  s_[0] ^= s_[3];
  s_[2] ^= t;
  s_[3] = rotl(s_[3], 45);
  return result;
}

std::int64_t Rng::uniform_int(std::int64_t lo, std::int64_t hi) {
  if (hi < lo) throw Error("Rng::uniform_int: empty range");
  const std::uint64_t span = static_cast<std::uint64_t>(hi - lo) + 1;
  if (span == 0) return static_cast<std::int64_t>(next_u64());
  // Lemire-free rejection keeps it simple and unbiased.
  const std::uint64_t limit = UINT64_MAX - UINT64_MAX % span;
  std::uint64_t value;
  do {
    value = next_u64();
  } while (value >= limit);
  return lo + static_cast<std::int64_t>(value % span);
}

double Rng::uniform() { return static_cast<double>(next_u64() >> 11) * 0x1.0p-53; }

double Rng::normal() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  double u1;
  do {
    u1 = uniform();
  } while (u1 <= 0.0);
  const double u2 = uniform();
  const double radius = std::sqrt(-2.0 * std::log(u1));
  const double angle = 6.283185307179586 * u2;
  spare_ = radius * std::sin(angle);
  has_spare_ = true;
  return radius * std::cos(angle);
}

}  // namespace haif
