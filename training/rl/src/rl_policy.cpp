#include "haif/rl/rl_policy.hpp"

#include "haif/core/rng.hpp"
#include "haif/env/types.hpp"
#include "rl_checkpoint.hpp"

namespace haif::rl {

struct RlPolicy::Impl {
  RlCheckpoint checkpoint;
  LstmState state, explorer_state;
  Rng sampler{0};
};

RlPolicy::RlPolicy(const std::string& path) : impl_(std::make_unique<Impl>()) {
  impl_->checkpoint = load_rl_checkpoint(path);
  impl_->checkpoint.archive.reset();  // the weights are read: the file's bytes can go
  impl_->checkpoint.models.policy->eval();
  if (impl_->checkpoint.models.explorer) impl_->checkpoint.models.explorer->eval();
  reset();
}

RlPolicy::~RlPolicy() = default;
RlPolicy::RlPolicy(RlPolicy&&) noexcept = default;
RlPolicy& RlPolicy::operator=(RlPolicy&&) noexcept = default;

void RlPolicy::reset() {
  impl_->state = impl_->checkpoint.models.policy->initial_state(1);
  if (impl_->checkpoint.models.explorer) impl_->explorer_state = impl_->checkpoint.models.explorer->initial_state(1);
}

void RlPolicy::reset_sampler(std::uint64_t seed) { impl_->sampler = Rng(seed); }

int RlPolicy::act(const std::uint8_t* symbolic_view, bool greedy) {
  torch::NoGradGuard no_grad;
  const torch::Tensor view = torch::from_blob(const_cast<std::uint8_t*>(symbolic_view), {1, 147}, torch::kUInt8);
  RlModels& m = impl_->checkpoint.models;
  PolicyStep out = m.policy->step(view, impl_->state);
  impl_->state = out.state;
  torch::Tensor logits = out.logits;
  if (m.explorer) {
    PolicyStep guide = m.explorer->step(view, impl_->explorer_state);
    impl_->explorer_state = guide.state;
    logits = logits + guide.logits;
  }
  const torch::Tensor host = logits.contiguous();
  return greedy ? greedy_action(host.data_ptr<float>()) : sample_action(host.data_ptr<float>(), impl_->sampler);
}

const RlConfig& RlPolicy::config() const { return impl_->checkpoint.config; }
std::int64_t RlPolicy::step() const { return impl_->checkpoint.step; }
const nlohmann::json& RlPolicy::run() const { return impl_->checkpoint.run; }

RlCheckpointInfo check_rl_checkpoint(const std::string& path) {
  const RlCheckpoint c = load_rl_checkpoint(path);
  return {c.step, c.run, c.config};
}

}  // namespace haif::rl
