#include "haif/models/allocentric_model.hpp"

#include <cmath>

#include "haif/env/types.hpp"

namespace haif::models {
namespace F = torch::nn::functional;
namespace {

torch::nn::Conv2d conv(int64_t in, int64_t out, int64_t kernel, int64_t stride = 1, int64_t padding = 0, int64_t dilation = 1) {
  return torch::nn::Conv2d(torch::nn::Conv2dOptions(in, out, kernel).stride(stride).padding(padding).dilation(dilation));
}

}  // namespace

AllocentricModelImpl::AllocentricModelImpl(const AlloModelConfig& config) : config_(config) {
  config_.validate();
  const int64_t d = config_.cell_latent, ce = config_.encoder_channels, hm = config_.map_channels;
  const int64_t cf = config_.room_features, cd = config_.decoder_channels, pe = config_.pose_encoding;
  const int64_t desc = config_.descriptor;

  // View cell (i, j) of a pose facing f shows the cell f * (6 - j) + right * (i - 3) away, as the
  // environment's view_to_world.
  std::vector<int64_t> offsets;
  for (int dir = 0; dir < 4; ++dir) {
    const env::Vec2 f = env::direction_vector(dir);
    const env::Vec2 r{-f.y, f.x};
    for (int j = 0; j < 7; ++j) {
      for (int i = 0; i < 7; ++i) {
        offsets.push_back(f.x * (6 - j) + r.x * (i - 3));
        offsets.push_back(f.y * (6 - j) + r.y * (i - 3));
      }
    }
  }
  view_offsets_ = register_buffer("view_offsets", torch::tensor(offsets, torch::kLong).reshape({4, 49, 2}));

  enc_pose_ = register_module("enc_pose", torch::nn::Linear(torch::nn::LinearOptions(3, pe).bias(false)));
  dec_pose_ = register_module("dec_pose", torch::nn::Linear(torch::nn::LinearOptions(3, pe).bias(false)));
  // One 8x8 stride-8 convolution reads each rendered tile (the views are 7x7 tiles of 8x8 px).
  enc_patch_ = register_module("enc_patch", conv(3, ce, 8, 8));
  enc_position_ = register_parameter("enc_position", torch::zeros({1, ce, 7, 7}));
  enc_conv1_ = register_module("enc_conv1", conv(ce, ce, 3, 1, 1));
  enc_conv2_ = register_module("enc_conv2", conv(ce, ce, 3, 1, 1));
  enc_film1_ = register_module("enc_film1", torch::nn::Linear(pe, 2 * ce));
  enc_film2_ = register_module("enc_film2", torch::nn::Linear(pe, 2 * ce));
  enc_out_ = register_module("enc_out", conv(ce, 2 * d, 1));

  room_conv1_ = register_module("room_conv1", conv(2 * d, hm, 3, 1, 1));
  room_summary_ = register_module("room_summary", torch::nn::Linear(hm, desc));
  room_broadcast_ = register_module("room_broadcast", torch::nn::Linear(desc, hm));
  room_conv2_ = register_module("room_conv2", conv(hm, hm, 3, 1, 1));
  // Dilated, so that three layers see across a room of 8 tiles.
  room_conv3_ = register_module("room_conv3", conv(hm, hm, 3, 1, 2, 2));
  room_out_ = register_module("room_out", conv(hm, cf, 1));
  outside_feature_ = register_parameter("outside_feature", torch::zeros({cf}));

  dec_position_ = register_parameter("dec_position", torch::zeros({1, cf, 7, 7}));
  dec_conv1_ = register_module("dec_conv1", conv(cf, cd, 3, 1, 1));
  dec_conv2_ = register_module("dec_conv2", conv(cd, cd, 3, 1, 1));
  dec_film1_ = register_module("dec_film1", torch::nn::Linear(pe + desc, 2 * cd));
  dec_film2_ = register_module("dec_film2", torch::nn::Linear(pe + desc, 2 * cd));
  // Each tile's 8x8x3 pixels from its own features.
  dec_out_ = register_module("dec_out", conv(cd, 3 * 64, 1));
}

torch::Tensor AllocentricModelImpl::act(const torch::Tensor& x) const {
  return F::leaky_relu(x, F::LeakyReLUFuncOptions().negative_slope(config_.leaky_slope));
}

torch::Tensor AllocentricModelImpl::pose_encoding(torch::nn::Linear& projection, const torch::Tensor& poses) const {
  return torch::sin(projection->forward(poses.to(torch::kFloat)));
}

torch::Tensor AllocentricModelImpl::film(const torch::Tensor& x, const torch::Tensor& gamma_beta) {
  // 1 + gamma: an untrained layer starts as the identity (the reference uses gamma alone).
  const auto halves = gamma_beta.chunk(2, 1);
  return x * (1.0 + halves[0].unsqueeze(-1).unsqueeze(-1)) + halves[1].unsqueeze(-1).unsqueeze(-1);
}

torch::Tensor AllocentricModelImpl::view_cells(const torch::Tensor& poses) const {
  const int64_t half = config_.grid / 2;
  const torch::Tensor p = poses.to(torch::kLong);
  const torch::Tensor offsets = view_offsets_.index_select(0, p.select(1, 2).remainder(4));  // [N, 49, 2]
  const torch::Tensor x = p.select(1, 0).unsqueeze(1) + offsets.select(2, 0);
  const torch::Tensor y = p.select(1, 1).unsqueeze(1) + offsets.select(2, 1);
  const torch::Tensor inside = x.abs().le(half).logical_and(y.abs().le(half));
  const torch::Tensor index = (y + half) * config_.grid + (x + half);
  return torch::where(inside, index, torch::full_like(index, config_.cells()));
}

ViewEvidence AllocentricModelImpl::encode(const torch::Tensor& images, const torch::Tensor& poses) {
  const int64_t n = images.size(0), d = config_.cell_latent;
  const torch::Tensor e = pose_encoding(enc_pose_, poses);
  torch::Tensor h = act(enc_patch_->forward(images) + enc_position_);
  h = act(film(enc_conv1_->forward(h), enc_film1_->forward(e)));
  h = act(film(enc_conv2_->forward(h), enc_film2_->forward(e)));
  const torch::Tensor out = enc_out_->forward(h).reshape({n, 2 * d, 49}).transpose(1, 2);  // [N, 49, 2D]
  const torch::Tensor std = F::softplus(out.narrow(2, d, d)) + config_.min_std;
  return {view_cells(poses), out.narrow(2, 0, d), std.pow(-2)};
}

PlaceBelief AllocentricModelImpl::prior(int64_t batch) const {
  const auto options = view_offsets_.options().dtype(torch::kFloat);
  return {torch::zeros({batch, config_.cells() + 1, config_.cell_latent}, options),
          torch::ones({batch, config_.cells() + 1, config_.cell_latent}, options)};
}

PlaceBelief AllocentricModelImpl::fuse(const PlaceBelief& belief, const ViewEvidence& evidence) const {
  // The product of Gaussians with each factor's variance floored (DiagonalGaussian::product),
  // applied only where the view shows something: cells it does not show keep their belief.
  const double max_precision = 1.0 / config_.variance_floor;
  const torch::Tensor index = evidence.cells.unsqueeze(-1).expand_as(evidence.mean);
  const torch::Tensor own = belief.precision.clamp_max(max_precision);
  const torch::Tensor seen_precision = evidence.precision.clamp_max(max_precision);
  const torch::Tensor added = torch::zeros_like(belief.precision).scatter_add(1, index, seen_precision);
  const torch::Tensor weighted = torch::zeros_like(belief.mean).scatter_add(1, index, seen_precision * evidence.mean);
  const torch::Tensor shown = added.gt(0);
  const torch::Tensor precision = own + added;
  return {torch::where(shown, (belief.mean * own + weighted) / precision, belief.mean),
          torch::where(shown, precision, belief.precision)};
}

torch::Tensor AllocentricModelImpl::kl_to_prior(const PlaceBelief& belief) const {
  const torch::Tensor m = belief.mean.narrow(1, 0, config_.cells());
  const torch::Tensor p = belief.precision.narrow(1, 0, config_.cells());
  return 0.5 * (m.pow(2) + p.reciprocal() + p.log() - 1.0).sum({1, 2});
}

torch::Tensor AllocentricModelImpl::fusion_gain(const PlaceBelief& belief, const ViewEvidence& evidence) const {
  const double max_precision = 1.0 / config_.variance_floor;
  const int64_t n = evidence.cells.size(0), d = config_.cell_latent;
  const torch::Tensor flat = evidence.cells.reshape({-1});
  const torch::Tensor mb = belief.mean[0].index_select(0, flat).reshape({n, 49, d});
  const torch::Tensor pb = belief.precision[0].index_select(0, flat).reshape({n, 49, d});
  const torch::Tensor own = pb.clamp_max(max_precision);
  const torch::Tensor seen = evidence.precision.clamp_max(max_precision);
  const torch::Tensor pa = own + seen;
  const torch::Tensor ma = (mb * own + evidence.mean * seen) / pa;
  const torch::Tensor ratio = pb / pa;
  const torch::Tensor term = 0.5 * (ratio + pb * (ma - mb).pow(2) - 1.0 - ratio.log());
  const torch::Tensor inside = evidence.cells.lt(config_.cells()).unsqueeze(-1).to(term.scalar_type());
  return (term * inside).sum({1, 2});
}

torch::Tensor AllocentricModelImpl::precision_gain(const PlaceBelief& belief, const ViewEvidence& evidence) const {
  const double max_precision = 1.0 / config_.variance_floor;
  const int64_t n = evidence.cells.size(0), d = config_.cell_latent;
  const torch::Tensor pb = belief.precision[0].index_select(0, evidence.cells.reshape({-1})).reshape({n, 49, d});
  const torch::Tensor own = pb.clamp_max(max_precision);
  const torch::Tensor term = 0.5 * ((own + evidence.precision.clamp_max(max_precision)) / own).log();
  const torch::Tensor inside = evidence.cells.lt(config_.cells()).unsqueeze(-1).to(term.scalar_type());
  return (term * inside).sum({1, 2});
}

torch::Tensor AllocentricModelImpl::kl(const PlaceBelief& after, const PlaceBelief& before) const {
  const torch::Tensor ma = after.mean.narrow(1, 0, config_.cells()), pa = after.precision.narrow(1, 0, config_.cells());
  const torch::Tensor mb = before.mean.narrow(1, 0, config_.cells()), pb = before.precision.narrow(1, 0, config_.cells());
  const torch::Tensor ratio = pb / pa;
  return 0.5 * (ratio + pb * (ma - mb).pow(2) - 1.0 - ratio.log()).sum({1, 2});
}

torch::Tensor AllocentricModelImpl::sample(const PlaceBelief& belief) const {
  // Cells no view has shown stay at the prior mean, as they are when the agent decodes the mean:
  // noise there in training and none at run time would shift every statistic pooled over them.
  const torch::Tensor shown = belief.precision.gt(1.0 + 1e-6).to(belief.mean.scalar_type());
  return belief.mean + torch::randn_like(belief.mean) * belief.precision.rsqrt() * shown;
}

RoomFeatures AllocentricModelImpl::decode_room(const torch::Tensor& latent, const PlaceBelief& belief) {
  const int64_t b = latent.size(0), g = config_.grid, cells = config_.cells();
  // How much the cell is known, 0 (prior) .. 1 (floored), so the decoder can tell guess from sight.
  const double full = std::log(2.0 / config_.variance_floor);
  const torch::Tensor known = (belief.precision.narrow(1, 0, cells).log() / full).clamp(0.0, 1.0);
  const torch::Tensor x = torch::cat({latent.narrow(1, 0, cells), known}, 2).transpose(1, 2).reshape({b, -1, g, g});
  torch::Tensor h = act(room_conv1_->forward(x));
  // The summary pools over the cells seen, weighted by how well: an average over the whole grid
  // would drown a room's floor colour in the unknown cells, and the colour is what the unseen
  // part of a room shares with the seen part.
  const torch::Tensor weight = known.mean(2);  // [B, cells]
  const torch::Tensor flat = h.reshape({b, config_.map_channels, cells});
  const torch::Tensor seen = (flat * weight.unsqueeze(1)).sum(2) / (weight.sum(1, true) + 1e-3);
  const torch::Tensor summary = act(room_summary_->forward(seen));
  h = h + room_broadcast_->forward(summary).unsqueeze(-1).unsqueeze(-1);
  h = act(room_conv2_->forward(h));
  h = act(room_conv3_->forward(h));
  const torch::Tensor features = room_out_->forward(h).reshape({b, config_.room_features, cells}).transpose(1, 2);
  const torch::Tensor outside = outside_feature_.view({1, 1, -1}).expand({b, 1, config_.room_features});
  return {torch::cat({features, outside}, 1), summary};
}

torch::Tensor AllocentricModelImpl::render(const RoomFeatures& room, const torch::Tensor& poses) {
  const int64_t b = poses.size(0), q = poses.size(1), cf = config_.room_features;
  const torch::Tensor flat_poses = poses.reshape({b * q, 3});
  const torch::Tensor cells = view_cells(flat_poses).reshape({b, q * 49, 1}).expand({b, q * 49, cf});
  torch::Tensor h = room.cells.gather(1, cells).reshape({b * q, 7, 7, cf}).permute({0, 3, 1, 2});
  h = h + dec_position_;
  const torch::Tensor descriptor = room.descriptor.unsqueeze(1).expand({b, q, config_.descriptor}).reshape({b * q, -1});
  const torch::Tensor condition = torch::cat({pose_encoding(dec_pose_, flat_poses), descriptor}, 1);
  h = act(film(dec_conv1_->forward(h), dec_film1_->forward(condition)));
  h = act(film(dec_conv2_->forward(h), dec_film2_->forward(condition)));
  const torch::Tensor pixels = torch::sigmoid(F::pixel_shuffle(dec_out_->forward(h), 8));
  return pixels.reshape({b, q, 3, 56, 56});
}

}  // namespace haif::models
