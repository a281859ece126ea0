#pragma once
// The allocentric model: what a place (a room) looks like, from a handful of views and poses.
// Poses are integer (x, y, direction) in the place's own frame: the first pose of the place is
// (0, 0, 0), +x its heading, +y its right (REFERENCE.md §4.3).
//
// A belief is a diagonal Gaussian per cell of a grid centred on that first pose, starting at the
// prior N(0, I). A view is evidence about the 49 cells it shows (encoder with FiLM on the pose),
// fused by a product of Gaussians whose factors have a variance floor. The room decoder turns a
// latent grid into per-cell room features once; a view at any pose is then rendered from the 7x7
// cells it shows (renderer with FiLM on the pose and the room descriptor), which makes many poses
// cheap (docs/ALLOCENTRIC_MODEL.md).
#include <torch/torch.h>

#include "haif/models/allo_config.hpp"

namespace haif::models {

// Evidence of N views: the cells they show and a Gaussian per shown cell.
struct ViewEvidence {
  torch::Tensor cells;      // [N, 49] long, grid index or grid*grid for "outside the grid"
  torch::Tensor mean;       // [N, 49, D]
  torch::Tensor precision;  // [N, 49, D], 1 / variance
};

// B beliefs over the grid (mean and precision [B, cells + 1, D]; the last row collects what falls
// outside the grid and is never read).
struct PlaceBelief {
  torch::Tensor mean;
  torch::Tensor precision;
};

struct RoomFeatures {
  torch::Tensor cells;       // [B, cells + 1, room_features]; last row: "outside the grid"
  torch::Tensor descriptor;  // [B, descriptor]
};

class AllocentricModelImpl : public torch::nn::Module {
 public:
  explicit AllocentricModelImpl(const AlloModelConfig& config);
  const AlloModelConfig& config() const { return config_; }

  // Grid cells shown by view cell (i, j) (index j * 7 + i) at each pose [N, 3] long.
  torch::Tensor view_cells(const torch::Tensor& poses) const;
  // images [N, 3, 56, 56] in [0, 1], poses [N, 3] long.
  ViewEvidence encode(const torch::Tensor& images, const torch::Tensor& poses);

  PlaceBelief prior(int64_t batch) const;
  // Fuses one view per belief: evidence rows [B] into beliefs [B].
  PlaceBelief fuse(const PlaceBelief& belief, const ViewEvidence& evidence) const;
  // KL(belief || N(0, I)) summed over cells: [B].
  torch::Tensor kl_to_prior(const PlaceBelief& belief) const;
  // For each of N views, KL(belief fused with that view || belief) for one belief (batch 1),
  // computed on the 49 cells the view shows (the others do not change): [N].
  torch::Tensor fusion_gain(const PlaceBelief& belief, const ViewEvidence& evidence) const;
  // The expected information gain of those views about the place latent, by their precision
  // alone: 0.5 sum log(precision after / precision before), the mutual information of a Gaussian
  // belief and a Gaussian observation. It falls as the cells become known, whatever the mean of
  // the re-encoded prediction (whose round-trip bias fusion_gain weighs by the precision): [N].
  torch::Tensor precision_gain(const PlaceBelief& belief, const ViewEvidence& evidence) const;
  // KL(after || before) summed over cells: [B].
  torch::Tensor kl(const PlaceBelief& after, const PlaceBelief& before) const;

  // The room decoder, once per belief; `latent` [B, cells + 1, D] is the belief mean or a sample.
  RoomFeatures decode_room(const torch::Tensor& latent, const PlaceBelief& belief);
  // Views at poses [B, Q, 3] long: [B, Q, 3, 56, 56] in [0, 1].
  torch::Tensor render(const RoomFeatures& room, const torch::Tensor& poses);

  // Reparameterised sample of a belief; cells still at the prior keep its mean.
  torch::Tensor sample(const PlaceBelief& belief) const;

 private:
  torch::Tensor act(const torch::Tensor& x) const;
  torch::Tensor pose_encoding(torch::nn::Linear& projection, const torch::Tensor& poses) const;
  static torch::Tensor film(const torch::Tensor& x, const torch::Tensor& gamma_beta);

  AlloModelConfig config_;
  torch::Tensor view_offsets_;  // [4, 49, 2] long: cell offsets of each view cell per direction
  torch::nn::Linear enc_pose_{nullptr}, dec_pose_{nullptr};
  torch::nn::Conv2d enc_patch_{nullptr}, enc_conv1_{nullptr}, enc_conv2_{nullptr}, enc_out_{nullptr};
  torch::Tensor enc_position_;
  torch::nn::Linear enc_film1_{nullptr}, enc_film2_{nullptr};
  torch::nn::Conv2d room_conv1_{nullptr}, room_conv2_{nullptr}, room_conv3_{nullptr}, room_out_{nullptr};
  torch::nn::Linear room_summary_{nullptr}, room_broadcast_{nullptr};
  torch::Tensor outside_feature_;
  torch::Tensor dec_position_;
  torch::nn::Conv2d dec_conv1_{nullptr}, dec_conv2_{nullptr}, dec_out_{nullptr};
  torch::nn::Linear dec_film1_{nullptr}, dec_film2_{nullptr};
};
TORCH_MODULE(AllocentricModel);

}  // namespace haif::models
