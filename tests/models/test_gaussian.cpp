// The diagonal Gaussian against closed forms.
#include <torch/torch.h>

#include <catch2/catch.hpp>

#include "haif/models/gaussian.hpp"

using haif::models::DiagonalGaussian;

TEST_CASE("KL, log-prob and entropy match their closed forms", "[models][gaussian]") {
  const DiagonalGaussian p(torch::tensor({{1.0, 0.0}}), torch::tensor({{2.0, 0.5}}));
  const DiagonalGaussian q(torch::tensor({{0.0, 0.0}}), torch::tensor({{1.0, 1.0}}));
  // KL = sum 0.5 (s1^2/s2^2 + (m1-m2)^2/s2^2 - 1 - ln(s1^2/s2^2))
  const double expected = 0.5 * (4.0 + 1.0 - 1.0 - std::log(4.0)) + 0.5 * (0.25 - 1.0 - std::log(0.25));
  CHECK(p.kl(q).item<double>() == Approx(expected).epsilon(1e-5));
  CHECK(p.kl(p).item<double>() == Approx(0.0).margin(1e-6));
  const double log_prob = -0.5 * 0.0 - std::log(2.0) - 0.5 * std::log(2 * M_PI) + (-0.5 * 4.0 - std::log(0.5) - 0.5 * std::log(2 * M_PI));
  CHECK(p.log_prob(torch::tensor({{1.0, 1.0}})).item<double>() == Approx(log_prob).epsilon(1e-5));
  CHECK(q.entropy().item<double>() == Approx(2 * 0.5 * std::log(2 * M_PI * M_E)).epsilon(1e-5));
}

TEST_CASE("the product of Gaussians is precision-weighted and floors the variance", "[models][gaussian]") {
  const DiagonalGaussian a(torch::tensor({0.0}), torch::tensor({1.0}));
  const DiagonalGaussian b(torch::tensor({3.0}), torch::tensor({std::sqrt(2.0)}));
  const DiagonalGaussian ab = a.product(b, 1e-6);
  // precisions 1 and 0.5: mean (0*1 + 3*0.5) / 1.5 = 1, variance 1 / 1.5
  CHECK(ab.mean.item<double>() == Approx(1.0).epsilon(1e-5));
  CHECK(ab.std.item<double>() * ab.std.item<double>() == Approx(1.0 / 1.5).epsilon(1e-5));
  const DiagonalGaussian certain(torch::tensor({5.0}), torch::tensor({0.0}));
  const DiagonalGaussian floored = a.product(certain, 0.01);
  CHECK(floored.std.item<double>() > 0.0);
  CHECK(floored.mean.item<double>() == Approx(5.0 / 1.01).epsilon(1e-4));
}

TEST_CASE("samples are reparameterised: gradients reach mean and std", "[models][gaussian]") {
  torch::Tensor mean = torch::zeros({4}, torch::requires_grad());
  torch::Tensor std = torch::ones({4}, torch::requires_grad());
  DiagonalGaussian(mean, std).sample(torch::ones({4})).sum().backward();
  CHECK(mean.grad().sum().item<double>() == Approx(4.0));
  CHECK(std.grad().sum().item<double>() == Approx(4.0));
}
