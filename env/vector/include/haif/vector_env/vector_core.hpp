#pragma once
// n SeededEnvs stepped together, writing into caller-owned arrays (the numpy buffers of the
// Python VectorEnv), with gymnasium's same-step auto-reset: an env whose episode ended is reset
// in the same step; its last observation goes to the final_* arrays and has_final marks it.
// Free of Python, so that the binding can run it without the GIL.
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "haif/env/view_update.hpp"
#include "haif/perturb/perturbed_observations.hpp"
#include "haif/vector_env/seeded_env.hpp"
#include "haif/vector_env/thread_pool.hpp"

namespace haif::vector_env {

// Row i of every array belongs to env i. rgb/symbolic (and their final_ twins) are null when the
// observation kind has none. The same buffers must be passed to every reset and step, and only
// this core may write `rgb`: its rows are updated, not rewritten.
struct VectorBuffers {
  std::uint8_t* rgb = nullptr;             // n x 56 x 56 x 3
  std::uint8_t* symbolic = nullptr;        // n x 7 x 7 x 3
  std::uint8_t* final_rgb = nullptr;
  std::uint8_t* final_symbolic = nullptr;
  double* reward = nullptr;                // n
  bool* terminated = nullptr;
  bool* truncated = nullptr;
  bool* has_final = nullptr;
  bool* collision = nullptr;
  std::int32_t* odometry = nullptr;        // n x 3: x, y, heading
  std::int32_t* motion = nullptr;          // n x 2: forward, turn
  std::int32_t* step = nullptr;            // steps into the episode (0 after a reset)
  std::uint64_t* seed = nullptr;           // maze seed of the episode now running
  double* final_episode_return = nullptr;  // of an episode that just ended (has_final)
  std::int32_t* final_episode_length = nullptr;
};

class VectorCore {
 public:
  // Env i plays seeds seed + i, seed + i + n, seed + i + 2n, ...
  VectorCore(std::shared_ptr<const EnvSpec> spec, int n, std::uint64_t seed, int threads);

  int size() const { return static_cast<int>(envs_.size()); }
  int threads() const { return pool_.threads(); }
  // All envs; with a seed, env i restarts its sequence at seed + i.
  void reset(std::optional<std::uint64_t> seed, const VectorBuffers& out);
  // actions: n values, each already checked to be in 0..3.
  void step(const std::int64_t* actions, const VectorBuffers& out);
  // Env i replays an episode: the maze of `seed` reset, then `actions` (none may end it). What a
  // training checkpoint keeps instead of an environment's state, so that a resumed run's envs
  // stand where the interrupted run's stood. Its seed sequence goes on from `seed`. Throws
  // FormatError for an action outside 0..3 or an episode that ends before its last action.
  void replay(int i, std::uint64_t seed, const std::vector<std::int64_t>& actions, const VectorBuffers& out);
  ObservationKind observation_kind() const { return kind_; }
  // Env i as it is after the last reset or step (a finished episode already reset): for
  // training code that reads more than the arrays carry (C-BET's panorama).
  const env::Environment& environment(int i) const { return envs_[i].environment(); }

 private:
  // The small per-env outputs of a step, one cache line per env, kept by the thread that steps
  // the env. 64 bools fill one cache line, so two threads writing `terminated[i]` as they step
  // env after env would pass that line between their cores for every env; each thread copies
  // its block's signals out in one burst when the block is done instead.
  struct alignas(64) Signals {
    double reward = 0.0;
    double final_episode_return = 0.0;
    std::uint64_t seed = 0;
    std::int32_t odometry[3] = {0, 0, 0};
    std::int32_t motion[2] = {0, 0};
    std::int32_t step = 0;
    std::int32_t final_episode_length = 0;
    bool terminated = false;
    bool truncated = false;
    bool has_final = false;
    bool collision = false;
  };

  // After env i's reset or step: its next perturbed frame (with EnvSpec::perturb).
  void start_episode(int i);
  void after_step(int i);
  // What env i's agent gets now: the environment's observation or its perturbed copy.
  const env::Observation& seen(int i) const;
  void write_observation(int i, const VectorBuffers& out, bool final_slot);
  void record_signals(int i);
  void publish_signals(int begin, int end, const VectorBuffers& out) const;

  ObservationKind kind_;
  std::vector<SeededEnv> envs_;  // symbolic-only: the RGB view is rendered into the output
  std::vector<Signals> signals_;
  // What each row of out.rgb shows, so that a step writes only the tiles that changed. Sound only
  // while nothing else writes those rows: the binding hands them to Python read-only.
  std::vector<env::DrawnView> drawn_;
  std::vector<double> episode_return_;
  perturb::PerturbSpec perturb_;
  std::vector<std::optional<perturb::PerturbedObservations>> perturbed_;  // empty optionals when clean
  ThreadPool pool_;
};

}  // namespace haif::vector_env
