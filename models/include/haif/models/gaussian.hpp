#pragma once
// A diagonal Gaussian over the last tensor dimension (REFERENCE.md §3.4), shared by the egocentric
// and allocentric models. Shapes: mean and std are [..., D]; every reduction sums over D.
#include <torch/torch.h>

namespace haif::models {

struct DiagonalGaussian {
  torch::Tensor mean;
  torch::Tensor std;

  DiagonalGaussian() = default;
  DiagonalGaussian(torch::Tensor mean_, torch::Tensor std_);

  // The reference stores a Gaussian as one tensor [mean || std] along the last dimension.
  static DiagonalGaussian from_packed(const torch::Tensor& packed);
  torch::Tensor packed() const;

  // Reparameterised sample mean + std * eps, differentiable in mean and std.
  torch::Tensor sample() const;
  torch::Tensor sample(const torch::Tensor& noise) const;
  // KL(this || other), closed form, summed over D: shape [...].
  torch::Tensor kl(const DiagonalGaussian& other) const;
  torch::Tensor log_prob(const torch::Tensor& x) const;
  torch::Tensor entropy() const;
  // Product of the two densities (precision-weighted mean), renormalised. Each variance is
  // floored at `variance_floor` first so that a near-certain factor cannot collapse the result.
  DiagonalGaussian product(const DiagonalGaussian& other, double variance_floor) const;
  // Moments of the equal-weight mixture of the rows along `dim`, kept as a Gaussian.
  DiagonalGaussian moment_match(int64_t dim) const;
};

}  // namespace haif::models
