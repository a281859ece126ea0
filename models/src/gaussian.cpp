#include "haif/models/gaussian.hpp"

#include <cmath>

#include "haif/core/error.hpp"

namespace haif::models {

DiagonalGaussian::DiagonalGaussian(torch::Tensor mean_, torch::Tensor std_) : mean(std::move(mean_)), std(std::move(std_)) {
  if (mean.sizes() != std.sizes()) throw Error("DiagonalGaussian: mean and std shapes differ");
}

DiagonalGaussian DiagonalGaussian::from_packed(const torch::Tensor& packed) {
  const auto halves = packed.chunk(2, -1);
  return DiagonalGaussian(halves[0], halves[1]);
}

torch::Tensor DiagonalGaussian::packed() const { return torch::cat({mean, std}, -1); }

torch::Tensor DiagonalGaussian::sample() const { return sample(torch::randn_like(mean)); }

torch::Tensor DiagonalGaussian::sample(const torch::Tensor& noise) const { return mean + std * noise; }

torch::Tensor DiagonalGaussian::kl(const DiagonalGaussian& other) const {
  // The reference's epsilon keeps a zero std from dividing by zero (REFERENCE.md §3.4).
  const torch::Tensor q_std = other.std + 1e-12;
  const torch::Tensor ratio = (std / q_std).pow(2);
  const torch::Tensor term = ((mean - other.mean) / q_std).pow(2) + ratio - ratio.log() - 1.0;
  return 0.5 * term.sum(-1);
}

torch::Tensor DiagonalGaussian::log_prob(const torch::Tensor& x) const {
  const torch::Tensor z = (x - mean) / std;
  return (-0.5 * z.pow(2) - std.log() - 0.5 * std::log(2.0 * M_PI)).sum(-1);
}

torch::Tensor DiagonalGaussian::entropy() const {
  return (std.log() + 0.5 * std::log(2.0 * M_PI * M_E)).sum(-1);
}

DiagonalGaussian DiagonalGaussian::product(const DiagonalGaussian& other, double variance_floor) const {
  const torch::Tensor v1 = std.pow(2).clamp_min(variance_floor);
  const torch::Tensor v2 = other.std.pow(2).clamp_min(variance_floor);
  const torch::Tensor sum = v1 + v2;
  return DiagonalGaussian((mean * v2 + other.mean * v1) / sum, (v1 * v2 / sum).sqrt());
}

DiagonalGaussian DiagonalGaussian::moment_match(int64_t dim) const {
  const torch::Tensor m = mean.mean(dim);
  const torch::Tensor second = (std.pow(2) + mean.pow(2)).mean(dim);
  return DiagonalGaussian(m, (second - m.pow(2)).clamp_min(0.0).sqrt());
}

}  // namespace haif::models
