#pragma once
// `haif train rl`: the learner (docs/RL_BASELINES.md). A synchronous IMPALA-style actor-critic:
// each update steps every training environment `unroll` steps with the current policy, adds the
// method's intrinsic bonus, and takes one RMSProp step on the V-trace loss. RUN/ holds
// checkpoint.pt (with optimizers), final.pt (weights only), metrics.jsonl (training and
// validation records), curves.csv (the learning curves) and validation.json (the last
// validation, bound to final.pt's sha256 for `haif export rl`).
#include <optional>
#include <string>

#include "haif/rl/rl_config.hpp"
#include "haif/training/run_options.hpp"

namespace haif::rl {

struct RlRequest {
  std::string config_path;       // empty: the defaults
  std::optional<Method> method;  // required for a fresh run; on a resume it must match the checkpoint's
  std::int64_t updates = 0;      // 0: the config's
  double minutes = -1.0;         // < 0: the config's
  // Fresh runs only (a resumed run keeps its own): learner.seed, and a C-BET transfer's explorer.
  std::optional<std::uint64_t> seed;
  std::string transfer_from;
  training::RunOptions run;      // data_dir unused
};

training::RunResult train_rl(const RlRequest& request);

}  // namespace haif::rl
