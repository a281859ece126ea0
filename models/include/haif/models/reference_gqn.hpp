#pragma once
// The authors' allocentric network as REFERENCE.md §4.1 describes it (without the unused pose
// decoder): one 32-d Gaussian per view from a strided convolutional encoder with FiLM on the pose,
// fused by a product of Gaussians, and a bilinear-upsampling decoder with FiLM on pose and latent.
// haif ships the tile-map design instead (allocentric_model.hpp); this one exists so that
// `haif bench allo` measures the two side by side.
#include <torch/torch.h>

#include "haif/models/gaussian.hpp"

namespace haif::models {

class ReferenceGqnImpl : public torch::nn::Module {
 public:
  ReferenceGqnImpl();
  // images [N, 3, 56, 56], poses [N, 3] float -> a Gaussian [N, 32] per view.
  DiagonalGaussian encode(const torch::Tensor& images, const torch::Tensor& poses);
  // latent [N, 32], poses [N, 3] float -> views [N, 3, 56, 56].
  torch::Tensor decode(const torch::Tensor& latent, const torch::Tensor& poses);

 private:
  torch::Tensor act(const torch::Tensor& x) const;
  torch::nn::Linear enc_pose_{nullptr}, dec_pose_{nullptr}, enc_head_{nullptr}, dec_input_{nullptr};
  torch::nn::Conv2d enc_stem_{nullptr};
  std::vector<torch::nn::Conv2d> enc_convs_, dec_convs_;
  std::vector<torch::nn::Linear> enc_films_, dec_films_;
};
TORCH_MODULE(ReferenceGqn);

}  // namespace haif::models
