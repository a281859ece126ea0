#include "haif/rl/count_bonus.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "haif/core/error.hpp"
#include "haif/env/view.hpp"

namespace haif::rl {

std::int64_t VisitCounts::add(const std::uint8_t* bytes, std::size_t size) {
  return ++counts_[std::string(reinterpret_cast<const char*>(bytes), size)];
}

namespace {

template <class T>
void put(std::string& out, T value) {
  out.append(reinterpret_cast<const char*>(&value), sizeof value);
}

template <class T>
T take(const std::string& bytes, std::size_t& at) {
  if (at > bytes.size() || bytes.size() - at < sizeof(T)) throw FormatError("visit counts: truncated");
  T value;
  std::memcpy(&value, bytes.data() + at, sizeof value);
  at += sizeof value;
  return value;
}

void expect_consumed(const std::string& bytes, std::size_t at) {
  if (at != bytes.size()) throw FormatError("visit counts: " + std::to_string(bytes.size() - at) + " bytes too many");
}

}  // namespace

void VisitCounts::save(std::string& out) const {
  // In key order: a table restored from a checkpoint iterates in another order than the table
  // it was saved from, and the same counts must write the same bytes.
  std::vector<const std::pair<const std::string, std::int64_t>*> entries;
  entries.reserve(counts_.size());
  for (const auto& entry : counts_) entries.push_back(&entry);
  std::sort(entries.begin(), entries.end(), [](const auto* a, const auto* b) { return a->first < b->first; });
  put<std::uint64_t>(out, counts_.size());
  for (const auto* entry : entries) {
    put<std::uint32_t>(out, static_cast<std::uint32_t>(entry->first.size()));
    out += entry->first;
    put<std::int64_t>(out, entry->second);
  }
}

void VisitCounts::restore(const std::string& bytes, std::size_t& at) {
  counts_.clear();
  const auto n = take<std::uint64_t>(bytes, at);
  for (std::uint64_t k = 0; k < n; ++k) {
    const auto size = take<std::uint32_t>(bytes, at);
    if (bytes.size() - at < size) throw FormatError("visit counts: truncated");
    std::string key = bytes.substr(at, size);
    at += size;
    const auto count = take<std::int64_t>(bytes, at);
    if (count < 1) throw FormatError("visit counts: a count below 1");
    counts_[std::move(key)] = count;
  }
}

std::string VisitCounts::state() const {
  std::string out;
  save(out);
  return out;
}

void VisitCounts::restore(const std::string& state) {
  std::size_t at = 0;
  restore(state, at);
  expect_consumed(state, at);
}

std::string CountBonus::state() const { return views_.state(); }

void CountBonus::restore(const std::string& state) { views_.restore(state); }

std::string CbetBonus::state() const {
  std::string out;
  for (std::uint64_t word : rng_.state()) put(out, word);
  views_.save(out);
  changes_.save(out);
  return out;
}

void CbetBonus::restore(const std::string& state) {
  std::size_t at = 0;
  std::vector<std::uint64_t> words;
  for (int k = 0; k < 6; ++k) words.push_back(take<std::uint64_t>(state, at));
  rng_.restore(words);
  views_.restore(state, at);
  changes_.restore(state, at);
  expect_consumed(state, at);
}

double CountBonus::bonus(const std::uint8_t* next_view) {
  return 1.0 / std::sqrt(static_cast<double>(views_.add(next_view, kViewBytes)));
}

double CbetBonus::bonus(const std::uint8_t* next_view, const std::uint8_t* panorama_before, const std::uint8_t* panorama_after) {
  if (reset_probability_ > 0.0 && rng_.bernoulli(reset_probability_)) {
    views_.clear();
    changes_.clear();
  }
  // Signed differences, as numpy's int arrays of the C-BET code give: a wrapped uint8 difference
  // would count a code going up by 251 as the same change as one going down by 5.
  std::int16_t change[kPanoramaBytes];
  for (int k = 0; k < kPanoramaBytes; ++k) change[k] = static_cast<std::int16_t>(panorama_after[k] - panorama_before[k]);
  const std::int64_t n_view = views_.add(next_view, kViewBytes);
  const std::int64_t n_change = changes_.add(reinterpret_cast<const std::uint8_t*>(change), sizeof(change));
  return 1.0 / static_cast<double>(n_view + n_change);
}

void panorama(const env::Environment& environment, std::uint8_t* out588) {
  const env::Grid grid = environment.current_grid();
  const env::Pose pose = environment.ground_truth().pose;
  for (int turn = 0; turn < 4; ++turn) {
    const env::Pose rotated{pose.x, pose.y, (pose.dir + turn) % 4};
    env::encode_symbolic(env::compute_view(grid, rotated), out588 + turn * kViewBytes);
  }
}

}  // namespace haif::rl
