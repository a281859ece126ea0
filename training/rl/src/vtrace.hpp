#pragma once
// V-trace (Espeholt et al. 2018, as torchbeast's vtrace.from_logits) and IMPALA's loss. In this
// synchronous learner the behaviour policy is the target policy at rollout time, so the
// importance ratios are 1 (up to rounding) and V-trace reduces to n-step returns bootstrapped
// from the baseline; the clipped ratios are kept so that the loss stays the IMPALA one.
#include <torch/torch.h>

namespace haif::rl {

struct VtraceReturns {
  torch::Tensor vs;                  // [T, B] value targets
  torch::Tensor pg_advantages;       // [T, B]
};

// All [T, B] except bootstrap [B]; discounts are 0 where an episode ended. No gradients.
VtraceReturns vtrace(const torch::Tensor& log_rhos, const torch::Tensor& discounts, const torch::Tensor& rewards,
                     const torch::Tensor& values, const torch::Tensor& bootstrap, double clip_rho = 1.0, double clip_pg_rho = 1.0);

struct ImpalaLoss {
  torch::Tensor total, policy, baseline, entropy;
};

// Sums over time and batch, as torchbeast's losses: the policy-gradient term, baseline_cost *
// 0.5 * (vs - V)^2, and entropy_cost * (-entropy).
ImpalaLoss impala_loss(const torch::Tensor& logits, const torch::Tensor& actions, const VtraceReturns& returns,
                       const torch::Tensor& values, double baseline_cost, double entropy_cost);

// log pi(a | .) for [T, B, A] logits and [T, B] actions.
torch::Tensor action_log_probs(const torch::Tensor& logits, const torch::Tensor& actions);

}  // namespace haif::rl
