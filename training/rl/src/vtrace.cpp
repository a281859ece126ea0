#include "vtrace.hpp"

namespace haif::rl {

torch::Tensor action_log_probs(const torch::Tensor& logits, const torch::Tensor& actions) {
  return torch::log_softmax(logits, -1).gather(-1, actions.unsqueeze(-1)).squeeze(-1);
}

VtraceReturns vtrace(const torch::Tensor& log_rhos, const torch::Tensor& discounts, const torch::Tensor& rewards,
                     const torch::Tensor& values, const torch::Tensor& bootstrap, double clip_rho, double clip_pg_rho) {
  torch::NoGradGuard no_grad;
  const torch::Tensor rhos = log_rhos.exp();
  const torch::Tensor clipped_rhos = rhos.clamp_max(clip_rho);
  const torch::Tensor cs = rhos.clamp_max(1.0);
  const torch::Tensor next_values = torch::cat({values.slice(0, 1), bootstrap.unsqueeze(0)}, 0);
  const torch::Tensor deltas = clipped_rhos * (rewards + discounts * next_values - values);
  const int64_t steps = values.size(0);
  std::vector<torch::Tensor> corrections(steps);
  torch::Tensor carry = torch::zeros_like(bootstrap);
  for (int64_t t = steps - 1; t >= 0; --t) {
    carry = deltas[t] + discounts[t] * cs[t] * carry;
    corrections[t] = carry;
  }
  VtraceReturns out;
  out.vs = torch::stack(corrections) + values;
  const torch::Tensor next_vs = torch::cat({out.vs.slice(0, 1), bootstrap.unsqueeze(0)}, 0);
  out.pg_advantages = rhos.clamp_max(clip_pg_rho) * (rewards + discounts * next_vs - values);
  return out;
}

ImpalaLoss impala_loss(const torch::Tensor& logits, const torch::Tensor& actions, const VtraceReturns& returns,
                       const torch::Tensor& values, double baseline_cost, double entropy_cost) {
  ImpalaLoss loss;
  loss.policy = -(action_log_probs(logits, actions) * returns.pg_advantages.detach()).sum();
  loss.baseline = baseline_cost * 0.5 * (returns.vs.detach() - values).pow(2).sum();
  const torch::Tensor log_policy = torch::log_softmax(logits, -1);
  loss.entropy = entropy_cost * (log_policy.exp() * log_policy).sum();
  loss.total = loss.policy + loss.baseline + loss.entropy;
  return loss;
}

}  // namespace haif::rl
