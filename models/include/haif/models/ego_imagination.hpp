#pragma once
// What the agent asks of the egocentric model, without LibTorch in sight: digest each real step,
// then imagine a batch of candidate policies in one call. Everything runs under
// torch::InferenceMode. The belief is K posterior samples; each policy is rolled out from all K
// (each sample keeps its own LSTM state), sampling the prior at every imagined step.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "haif/env/types.hpp"

namespace haif::models {

class EgocentricModelImpl;

struct Imagination {
  int policies = 0;
  int steps = 0;    // longest policy; entries past a shorter policy's end are 0
  int samples = 0;
  bool has_views = false;
  // [policy * steps + t]
  std::vector<float> collision_probability;  // mean over samples of P(collision of action t)
  // KL(moment-matched prior at t || current belief) / (2 * latent): the reference's
  // calculate_KL scale (REFERENCE.md §3.4), a per-step information gain.
  std::vector<float> info_gain;
  // Mean over pixels of 0.5 ln(2 pi e var) of the predicted pixel across samples (views only).
  std::vector<float> view_entropy;
  // Mean predicted view over samples, [policy][t][56][56][3] float in [0, 1] (views only).
  std::vector<float> views;

  float collision(int policy, int t) const { return collision_probability[static_cast<size_t>(policy) * steps + t]; }
  // Index of the first step whose mean collision probability exceeds `threshold` (the
  // reference rounds, i.e. 0.5), or the policy length when none does.
  int first_collision(int policy, int length, float threshold) const;
};

class EgoImaginer {
 public:
  // Loads a checkpoint (run checkpoint or shipped weights); FormatError when it is not one.
  EgoImaginer(const std::string& checkpoint_path, int samples, std::uint64_t seed);
  // Wraps a model in memory (tests, benchmarks); the imaginer shares, never copies, its weights.
  EgoImaginer(std::shared_ptr<EgocentricModelImpl> model, int samples, std::uint64_t seed);
  ~EgoImaginer();
  EgoImaginer(EgoImaginer&&) noexcept;
  EgoImaginer& operator=(EgoImaginer&&) noexcept;

  // Forgets the episode: zero state, as at training time.
  void reset();
  // One real step: the commanded action that led to this view (NoOp after reset) and the view
  // (56x56x3 uint8, the environment's layout). Returns the surprise KL(posterior || prior),
  // averaged over samples.
  float digest(env::Action action, const std::uint8_t* rgb);
  // All policies in one batch of policies * samples rollouts.
  Imagination imagine(const std::vector<std::vector<env::Action>>& policies, bool with_views) const;

  int samples() const;
  int latent_size() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace haif::models
