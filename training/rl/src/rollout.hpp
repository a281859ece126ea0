#pragma once
// The actor half of the learner: the training mazes stepped by haif_vector_env's VectorCore (one
// per room size), the policy sampling actions, and the count-based bonuses filled in as each step
// lands. One call to collect() is one unroll of every environment.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <torch/torch.h>

#include "haif/core/rng.hpp"
#include "haif/rl/count_bonus.hpp"
#include "haif/rl/rl_config.hpp"
#include "haif/vector_env/vector_core.hpp"
#include "policy_net.hpp"

namespace haif::rl {

struct Rollout {
  torch::Tensor views;        // [T + 1, N, 147] uint8: what the policy saw (after a reset where ended[t - 1])
  torch::Tensor next_views;   // [T, N, 147] uint8: the view step t led to (the last view of an ended episode)
  torch::Tensor actions;      // [T, N] int64
  torch::Tensor extrinsic;    // [T, N] float: the environment's reward
  torch::Tensor bonus;        // [T, N] float: the intrinsic bonus before its coefficient (Count, C-BET: here)
  torch::Tensor ended;        // [T, N] float: 1 where the episode ended at step t
  torch::Tensor explorer_logits;  // [T, N, 4] a C-BET transfer's frozen explorer logits, else undefined
  // [T, N] float, NovelD only: 1 where next_views[t] is a view its episode had not shown before
  // (the episodic count N_e(s') = 1), else undefined.
  torch::Tensor first_visit;
  LstmState initial;          // the policy state before step 0
};

// What the episodes that ended during one collect() did.
struct EpisodeStats {
  int episodes = 0;
  int goals = 0;  // ended on the white tile
  double return_sum = 0.0;
  double length_sum = 0.0;
};

class Actor {
 public:
  Actor(const RlConfig& config, std::uint64_t sampling_seed);
  Rollout collect(PolicyNet& policy, PolicyNet* explorer, EpisodeStats& stats);
  int envs() const { return envs_; }
  // Everything the next collect() depends on: the sampler, the policies' recurrent states, each
  // env's running episode (its maze seed and actions, replayed on restore) and the count tables,
  // so that a run resumed from a checkpoint collects what the uninterrupted run would have.
  void save(torch::serialize::OutputArchive& archive) const;
  // Throws FormatError naming `path` for state of another run's shape.
  void restore(torch::serialize::InputArchive& archive, const std::string& path);

 private:
  vector_env::VectorBuffers buffers(int core);
  void step_envs(const std::vector<std::int64_t>& actions);
  void fill_bonus(int t, Rollout& rollout);

  RlConfig config_;
  int envs_;
  int per_core_;
  std::vector<std::unique_ptr<vector_env::VectorCore>> cores_;
  // Host arrays of all N envs; core k writes rows [k * per_core, (k + 1) * per_core).
  std::vector<std::uint8_t> symbolic_, final_symbolic_;
  std::vector<double> reward_, final_return_;
  std::vector<std::int32_t> odometry_, motion_, step_, final_length_;
  std::vector<std::uint64_t> seed_;
  std::unique_ptr<bool[]> terminated_, truncated_, has_final_, collision_;
  std::vector<CountBonus> counts_;
  std::vector<CbetBonus> cbet_;
  std::vector<VisitCounts> episodic_;  // NovelD: each env's views of its running episode
  std::vector<std::uint8_t> panorama_;  // N x 588: each env's panorama before its next step
  LstmState state_, explorer_state_;
  Rng sampler_;
  std::vector<std::vector<std::int64_t>> episode_actions_;  // per env: its running episode's actions
};

}  // namespace haif::rl
