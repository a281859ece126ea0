#pragma once
// RL checkpoints: one LibTorch archive with the kind tag "haif.rl_checkpoint.v1", the run's
// RlConfig, the update count, the run record, the policy, the intrinsic module (RND, ICM) and a
// C-BET transfer's frozen explorer where the method has them, and optionally both optimizers and
// the actor's state (a run checkpoint, so that a resumed run goes on as the uninterrupted one).
// Opened only after torch_archive.hpp's guards; every way a file can be wrong is a FormatError
// naming it. Written atomically.
#include <memory>
#include <string>

#include <nlohmann/json.hpp>
#include <torch/torch.h>

#include "embedding_bonus.hpp"
#include "haif/rl/rl_config.hpp"
#include "policy_net.hpp"

namespace haif::rl {

struct RlModels {
  PolicyNet policy{nullptr};
  std::shared_ptr<EmbeddingBonus> bonus;  // RND, ICM; null otherwise
  PolicyNet explorer{nullptr};            // a C-BET transfer's frozen explorer; null otherwise
};

struct RlOptimizers {
  torch::optim::Optimizer* policy = nullptr;
  torch::optim::Optimizer* bonus = nullptr;
};

struct RlCheckpoint {
  RlConfig config;
  RlModels models;
  std::int64_t step = 0;
  nlohmann::json run;
  bool has_optimizer = false;
  std::shared_ptr<torch::serialize::InputArchive> archive;
};

// Builds the networks of `config` (explorer: only when it is a transfer, left null for the
// caller to load).
RlModels make_models(const RlConfig& config);

// `actor`, where given, is stored under "actor" (a run checkpoint's: see Actor::save).
void save_rl_checkpoint(const std::string& path, const RlConfig& config, RlModels& models, const RlOptimizers& optimizers,
                        std::int64_t step, const nlohmann::json& run, torch::serialize::OutputArchive* actor = nullptr);
RlCheckpoint load_rl_checkpoint(const std::string& path);
void restore_rl_optimizers(const RlCheckpoint& checkpoint, const RlOptimizers& optimizers, const std::string& path);

}  // namespace haif::rl
