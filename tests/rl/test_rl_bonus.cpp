// The intrinsic rewards and V-trace against values worked out by hand on tiny cases.
#include <cmath>
#include <cstring>

#include <catch2/catch.hpp>
#include <torch/torch.h>

#include "embedding_bonus.hpp"
#include "haif/env/environment.hpp"
#include "haif/env/maze.hpp"
#include "haif/rl/count_bonus.hpp"
#include "vtrace.hpp"

using namespace haif;
using namespace haif::rl;

namespace {

std::array<std::uint8_t, kViewBytes> view_of(std::uint8_t fill) {
  std::array<std::uint8_t, kViewBytes> v{};
  v.fill(fill);
  return v;
}

// Sets every weight of `module` to 0 and every bias to `bias`.
void constant_module(torch::nn::Module& module, double last_bias, const std::string& last_bias_name) {
  torch::NoGradGuard no_grad;
  for (auto& item : module.named_parameters()) {
    item.value().zero_();
    if (item.key() == last_bias_name) item.value().fill_(last_bias);
  }
}

}  // namespace

TEST_CASE("Count's bonus is 1/sqrt(N) of the next view's lifelong count", "[rl][bonus]") {
  CountBonus count;
  const auto a = view_of(1), b = view_of(2);
  CHECK(count.bonus(a.data()) == Approx(1.0));
  CHECK(count.bonus(a.data()) == Approx(1.0 / std::sqrt(2.0)));
  CHECK(count.bonus(b.data()) == Approx(1.0));
  CHECK(count.bonus(a.data()) == Approx(1.0 / std::sqrt(3.0)));
  CHECK(count.distinct_views() == 2);
}

TEST_CASE("C-BET's bonus is 1/(N(view) + N(change)), and a certain reset clears both tables", "[rl][bonus]") {
  CbetBonus cbet(0.0, 1);
  const auto view = view_of(3), other = view_of(4);
  std::array<std::uint8_t, kPanoramaBytes> before{}, after{}, turned{};
  after.fill(2);
  turned.fill(0);
  turned[5] = 7;
  CHECK(cbet.bonus(view.data(), before.data(), after.data()) == Approx(1.0 / 2));    // 1 + 1
  CHECK(cbet.bonus(view.data(), before.data(), after.data()) == Approx(1.0 / 4));    // 2 + 2
  CHECK(cbet.bonus(other.data(), before.data(), after.data()) == Approx(1.0 / 4));   // 1 + 3
  CHECK(cbet.bonus(view.data(), before.data(), turned.data()) == Approx(1.0 / 4));   // 3 + 1
  // A change up by 2 and one down by 254 are different changes (signed differences).
  std::array<std::uint8_t, kPanoramaBytes> high{};
  high.fill(254);
  std::array<std::uint8_t, kPanoramaBytes> zero{};
  CHECK(cbet.bonus(other.data(), high.data(), zero.data()) == Approx(1.0 / 3));     // 2 + 1
  CHECK(cbet.distinct_changes() == 3);

  CbetBonus always_reset(1.0, 1);
  for (int i = 0; i < 3; ++i) CHECK(always_reset.bonus(view.data(), before.data(), after.data()) == Approx(0.5));
}

TEST_CASE("The panorama starts with the agent's own view and turns right", "[rl][bonus]") {
  env::MazeConfig config;
  config.rooms_rows = 2;
  config.rooms_cols = 2;
  config.room_tiles = 3;
  env::Environment environment(env::generate_maze(config, 7), env::RenderMode::SymbolicOnly);
  environment.reset();
  std::array<std::uint8_t, kPanoramaBytes> before{}, after{};
  panorama(environment, before.data());
  CHECK(std::memcmp(before.data(), environment.observation().symbolic.data(), kViewBytes) == 0);
  environment.step(env::Action::TurnRight);
  panorama(environment, after.data());
  CHECK(std::memcmp(after.data(), environment.observation().symbolic.data(), kViewBytes) == 0);
  CHECK(std::memcmp(after.data(), before.data(), kPanoramaBytes) != 0);
}

TEST_CASE("RND's bonus is the L2 norm of predictor minus target, on hand-set weights", "[rl][bonus]") {
  NetConfig net;
  net.conv_channels = 4;
  net.embedding = 8;
  IntrinsicConfig intrinsic;
  RndBonus rnd(net, intrinsic);
  // Target: zero weights, last bias 1, so each of the 8 outputs is ELU(1) = 1; predictor: zeros.
  constant_module(*rnd.target, 1.0, "4.bias");
  constant_module(*rnd.predictor, 0.0, "");
  Rollout r;
  r.next_views = torch::randint(0, 11, {2, 3, kViewBytes}).to(torch::kUInt8);
  const BonusOutput out = rnd.score(r);
  REQUIRE(out.bonus.sizes() == torch::IntArrayRef({2, 3}));
  CHECK(out.bonus.min().item<double>() == Approx(std::sqrt(8.0)));
  CHECK(out.bonus.max().item<double>() == Approx(std::sqrt(8.0)));
  // Loss: rnd_loss_cost 0.1 x (sum over 2 steps of the batch mean sqrt(8)).
  CHECK(out.loss.item<double>() == Approx(0.1 * 2 * std::sqrt(8.0)));
  // Only the predictor trains.
  for (const auto& p : rnd.target->parameters()) CHECK_FALSE(p.requires_grad());
}

TEST_CASE("NovelD's bonus is max(e(s') - alpha e(s), 0) on a view new to the episode, 0 on a repeat", "[rl][bonus]") {
  NetConfig net;
  net.conv_channels = 4;
  net.embedding = 8;
  IntrinsicConfig intrinsic;  // alpha 0.5
  Rollout r;
  r.views = torch::randint(0, 11, {3, 3, kViewBytes}).to(torch::kUInt8);
  r.next_views = torch::randint(0, 11, {2, 3, kViewBytes}).to(torch::kUInt8);
  r.first_visit = torch::tensor({1.0F, 0.0F, 0.0F, 1.0F, 1.0F, 0.0F}).reshape({2, 3});
  // Constant networks: e = sqrt(8) for every view, before and after the step.
  const auto constant = [](NoveldBonus& b) {
    constant_module(*b.target, 1.0, "4.bias");
    constant_module(*b.predictor, 0.0, "");
  };
  const double e = std::sqrt(8.0);
  NoveldBonus noveld(net, intrinsic);
  constant(noveld);
  const BonusOutput out = noveld.score(r);
  CHECK(torch::allclose(out.bonus, 0.5 * e * r.first_visit));
  CHECK(out.loss.item<double>() == Approx(0.1 * 2 * e));  // RND's loss, on the next views
  CHECK(out.terms["first_visit_share"].get<double>() == Approx(0.5));
  // A novelty no higher than alpha times the last one's gives nothing.
  intrinsic.noveld_scale = 1.0;
  NoveldBonus flat(net, intrinsic);
  constant(flat);
  CHECK(flat.score(r).bonus.abs().max().item<double>() == 0.0);
  // Normalised: c * first_visit has mean c / 2 and standard deviation c / 2, so each bonus of a
  // first visit becomes 2; the running moments carry over to the next batch.
  intrinsic.noveld_scale = 0.5;
  intrinsic.normalise = true;
  NoveldBonus normalised(net, intrinsic);
  constant(normalised);
  CHECK(torch::allclose(normalised.score(r).bonus, 2.0 * r.first_visit));
  CHECK(torch::allclose(normalised.score(r).bonus, 2.0 * r.first_visit));  // the same batch again: same moments
  r.first_visit = torch::ones({2, 3});
  // 18 bonuses so far, 12 of them c: std = c sqrt(2/3 * 1/3).
  CHECK(torch::allclose(normalised.score(r).bonus, torch::full({2, 3}, 1.0 / std::sqrt(2.0 / 9.0))));
}

TEST_CASE("ICM's bonus is the forward model's error in embedding space, and its inverse loss is ln 4 when blind", "[rl][bonus]") {
  NetConfig net;
  net.conv_channels = 4;
  net.embedding = 8;
  IntrinsicConfig intrinsic;
  IcmBonus icm(net, intrinsic);
  // Embedding all zeros (phi = ELU(0) = 0), forward model predicting the constant 0.5, inverse
  // model uniform over the 4 actions.
  constant_module(*icm.embedding, 0.0, "");
  constant_module(*icm.forward_model, 0.5, "2.bias");
  constant_module(*icm.inverse, 0.0, "");
  Rollout r;
  r.views = torch::randint(0, 11, {3, 2, kViewBytes}).to(torch::kUInt8);
  r.next_views = torch::randint(0, 11, {2, 2, kViewBytes}).to(torch::kUInt8);
  r.actions = torch::tensor({0, 1, 2, 3}, torch::kInt64).reshape({2, 2});
  const BonusOutput out = icm.score(r);
  const double error = std::sqrt(8 * 0.25);
  CHECK(out.bonus.min().item<double>() == Approx(error));
  CHECK(out.bonus.max().item<double>() == Approx(error));
  CHECK(out.terms["forward_loss"].get<double>() == Approx(10.0 * 2 * error));
  CHECK(out.terms["inverse_loss"].get<double>() == Approx(0.1 * 2 * std::log(4.0)));
}

// E3B on a constant embedding: every view is phi = a 1 (|phi|^2 = s), so after k views of the
// episode C = ridge I + k phi phi^T and the bonus of the next is s / (ridge + k s).
TEST_CASE("E3B's bonus is phi^T C^-1 phi over the episode's views so far, afresh after its end", "[rl][bonus]") {
  NetConfig net;
  net.conv_channels = 4;
  net.embedding = 8;
  IntrinsicConfig intrinsic;  // ridge 0.1
  intrinsic.inverse_loss_cost = 1.0;
  E3bBonus e3b(net, intrinsic, 2);
  constant_module(*e3b.embedding, 0.5, "4.bias");
  constant_module(*e3b.inverse, 0.0, "");
  const double a = 0.5, s = 8 * a * a, ridge = 0.1;  // phi = ELU(0.5) = 0.5 in each of 8 dimensions
  const auto expected = [&](int k) { return s / (ridge + k * s); };
  Rollout r;
  r.views = torch::randint(0, 11, {4, 2, kViewBytes}).to(torch::kUInt8);
  r.next_views = torch::randint(0, 11, {3, 2, kViewBytes}).to(torch::kUInt8);
  r.actions = torch::tensor({0, 1, 2, 3, 0, 1}, torch::kInt64).reshape({3, 2});
  r.ended = torch::zeros({3, 2});
  r.ended[1][0] = 1.0F;  // env 0's episode ends at step 1; views[2] starts its next one
  const BonusOutput out = e3b.score(r);
  // Env 0: its first view, then steps 0 and 1; the new episode's first view, then step 2.
  CHECK(out.bonus[0][0].item<double>() == Approx(expected(1)));
  CHECK(out.bonus[1][0].item<double>() == Approx(expected(2)));
  CHECK(out.bonus[2][0].item<double>() == Approx(expected(1)));
  for (int t = 0; t < 3; ++t) CHECK(out.bonus[t][1].item<double>() == Approx(expected(t + 1)));
  // The inverse model is blind: its loss is ln 4 per step, summed over the 3 steps.
  CHECK(out.terms["inverse_loss"].get<double>() == Approx(3 * std::log(4.0)));
  // The next unroll carries the episodes on: its first view is the last one, already counted.
  r.ended = torch::zeros({3, 2});
  const BonusOutput next = e3b.score(r);
  CHECK(next.bonus[0][0].item<double>() == Approx(expected(2)));
  CHECK(next.bonus[0][1].item<double>() == Approx(expected(4)));
}

// Rank-one updates against the inverse taken directly, on views the (random) embedding tells apart.
TEST_CASE("E3B's rank-one updates keep C^-1 equal to the inverse of ridge I + sum phi phi^T", "[rl][bonus]") {
  NetConfig net;
  net.conv_channels = 4;
  net.embedding = 6;
  IntrinsicConfig intrinsic;
  intrinsic.ridge = 0.5;
  torch::manual_seed(3);
  E3bBonus e3b(net, intrinsic, 1);
  {
    torch::NoGradGuard no_grad;
    for (auto& p : e3b.embedding->parameters()) p.normal_(0.0, 3.0);  // features far from 0 on codes / 255
  }
  Rollout r;
  r.views = torch::randint(0, 11, {9, 1, kViewBytes}).to(torch::kUInt8);
  r.next_views = r.views.slice(0, 1, 9).clone();
  r.actions = torch::zeros({8, 1}, torch::kInt64);
  r.ended = torch::zeros({8, 1});
  const torch::Tensor bonus = e3b.score(r).bonus;
  torch::NoGradGuard no_grad;
  const torch::Tensor phi = e3b.embedding->forward(view_planes(r.views.reshape({9, -1}), 1.0 / 255.0)).to(torch::kFloat64);
  torch::Tensor c = torch::eye(6, torch::kFloat64) * 0.5 + torch::outer(phi[0], phi[0]);
  for (int t = 0; t < 8; ++t) {
    const torch::Tensor h = phi[t + 1];
    const double direct = torch::dot(h, torch::mv(torch::inverse(c), h)).item<double>();
    INFO(t);
    CHECK(bonus[t][0].item<double>() == Approx(direct).epsilon(1e-4));
    c = c + torch::outer(h, h);
  }
}

TEST_CASE("V-trace with on-policy ratios gives bootstrapped n-step returns", "[rl][vtrace]") {
  // Two steps, one env: rewards 1 and 2, discount 0.5, values 0, bootstrap 4.
  // vs_1 = 2 + 0.5 * 4 = 4; vs_0 = 1 + 0.5 * (0 + (4 - 0)) = 3; advantages r_t + 0.5 vs_{t+1} - V_t = 3, 4.
  const torch::Tensor zeros = torch::zeros({2, 1});
  const VtraceReturns out = vtrace(zeros, torch::full({2, 1}, 0.5), torch::tensor({1.0f, 2.0f}).reshape({2, 1}), zeros, torch::tensor({4.0f}));
  CHECK(out.vs[0][0].item<double>() == Approx(3.0));
  CHECK(out.vs[1][0].item<double>() == Approx(4.0));
  CHECK(out.pg_advantages[0][0].item<double>() == Approx(3.0));
  CHECK(out.pg_advantages[1][0].item<double>() == Approx(4.0));
  // An episode end (discount 0) cuts the bootstrap: vs_1 = 2, vs_0 = 1.
  const VtraceReturns cut = vtrace(zeros, torch::zeros({2, 1}), torch::tensor({1.0f, 2.0f}).reshape({2, 1}), zeros, torch::tensor({4.0f}));
  CHECK(cut.vs[0][0].item<double>() == Approx(1.0));
  CHECK(cut.vs[1][0].item<double>() == Approx(2.0));
  // A ratio above 1 is clipped to 1 in the targets.
  const VtraceReturns clipped = vtrace(torch::full({2, 1}, 1.0), torch::full({2, 1}, 0.5), torch::tensor({1.0f, 2.0f}).reshape({2, 1}), zeros,
                                       torch::tensor({4.0f}));
  CHECK(clipped.vs[0][0].item<double>() == Approx(3.0));
}
