#pragma once
// The two count-based intrinsic rewards, over the raw 147-byte symbolic view (MiniGrid's 7x7x3
// codes, used as the table key as the C-BET code does). Each environment has its own tables, as
// each actor process of the C-BET code has its own dicts. The method's coefficient is applied
// by the learner, not here.
#include <cstdint>
#include <string>
#include <unordered_map>

#include "haif/core/rng.hpp"
#include "haif/env/environment.hpp"

namespace haif::rl {

inline constexpr int kViewBytes = 147;
inline constexpr int kPanoramaBytes = 4 * kViewBytes;

// Exact visit counts of byte strings; add() returns the count including this visit.
class VisitCounts {
 public:
  std::int64_t add(const std::uint8_t* bytes, std::size_t size);
  void clear() { counts_.clear(); }
  std::size_t size() const { return counts_.size(); }
  // The table as bytes and back, for training checkpoints: a resumed run counts on from the
  // interrupted run's counts. restore() throws FormatError for bytes save() did not write.
  void save(std::string& out) const;
  void restore(const std::string& bytes, std::size_t& at);
  // The same for a table alone in its bytes (restore() refuses bytes left over).
  std::string state() const;
  void restore(const std::string& state);

 private:
  std::unordered_map<std::string, std::int64_t> counts_;
};

// Count (the C-BET code's count.py): lifelong count N of the next view, bonus 1 / sqrt(N).
class CountBonus {
 public:
  double bonus(const std::uint8_t* next_view);
  std::size_t distinct_views() const { return views_.size(); }
  std::string state() const;
  void restore(const std::string& state);

 private:
  VisitCounts views_;
};

// C-BET (Parisi et al. 2021): bonus 1 / (N(s') + N(c)), with N(s') the count of the next view
// and N(c) the count of the change c = panorama(t+1) - panorama(t) the step made. Before each
// step's counts, both tables are cleared with probability `reset_probability`.
class CbetBonus {
 public:
  CbetBonus(double reset_probability, std::uint64_t seed) : reset_probability_(reset_probability), rng_(seed) {}
  double bonus(const std::uint8_t* next_view, const std::uint8_t* panorama_before, const std::uint8_t* panorama_after);
  std::size_t distinct_views() const { return views_.size(); }
  std::size_t distinct_changes() const { return changes_.size(); }
  // Both tables and the reset draws' generator.
  std::string state() const;
  void restore(const std::string& state);

 private:
  double reset_probability_;
  Rng rng_;
  VisitCounts views_;
  VisitCounts changes_;
};

// The four views of the agent's cell, starting with its own heading and turning right, each in
// the symbolic encoding of the observation: what the C-BET code gets by rotating a copy of the
// environment. Doors are as they are now (in haif's maze a door opens when faced; the rotated
// views do not open it). Reads the true pose: training code only, never an agent.
void panorama(const env::Environment& environment, std::uint8_t* out588);

}  // namespace haif::rl
