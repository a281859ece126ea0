#pragma once
// A trained RL policy behind a torch-free header: what the rl:* agents and `haif export rl` use.
#include <cstdint>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "haif/rl/rl_config.hpp"

namespace haif::rl {

// One environment's policy with its LSTM state; a C-BET transfer policy carries its explorer.
class RlPolicy {
 public:
  // Loads RUN/final.pt, RUN/checkpoint.pt or a shipped weights file (FormatError naming it).
  explicit RlPolicy(const std::string& path);
  ~RlPolicy();
  RlPolicy(RlPolicy&&) noexcept;
  RlPolicy& operator=(RlPolicy&&) noexcept;

  void reset();  // a new episode: the recurrent state is cleared
  // The action for a 147-byte symbolic view: the argmax (greedy) or a sample from the policy,
  // drawn with haif's RNG from `seed` (set by reset_sampler).
  int act(const std::uint8_t* symbolic_view, bool greedy);
  void reset_sampler(std::uint64_t seed);
  const RlConfig& config() const;
  std::int64_t step() const;
  const nlohmann::json& run() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// An RL checkpoint's update count and run record, with every check of the loader.
struct RlCheckpointInfo {
  std::int64_t step = 0;
  nlohmann::json run;
  RlConfig config;
};
RlCheckpointInfo check_rl_checkpoint(const std::string& path);

}  // namespace haif::rl
