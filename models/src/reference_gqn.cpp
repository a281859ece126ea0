#include "haif/models/reference_gqn.hpp"

namespace haif::models {
namespace F = torch::nn::functional;
namespace {

constexpr int64_t kLatent = 32, kPose = 9;

// FiLM as the reference applies it: gamma * x + beta per channel (no "1 +").
torch::Tensor film(const torch::Tensor& x, torch::nn::Linear& layer, const torch::Tensor& condition) {
  const auto halves = layer->forward(condition).chunk(2, 1);
  return x * halves[0].unsqueeze(-1).unsqueeze(-1) + halves[1].unsqueeze(-1).unsqueeze(-1);
}

}  // namespace

ReferenceGqnImpl::ReferenceGqnImpl() {
  enc_pose_ = register_module("enc_pose", torch::nn::Linear(torch::nn::LinearOptions(3, kPose).bias(false)));
  dec_pose_ = register_module("dec_pose", torch::nn::Linear(torch::nn::LinearOptions(3, kPose).bias(false)));
  enc_stem_ = register_module("enc_stem", torch::nn::Conv2d(torch::nn::Conv2dOptions(3, 16, 1)));
  const int64_t enc[] = {16, 32, 64, 128};
  for (int i = 0; i < 3; ++i) {
    enc_convs_.push_back(register_module("enc_conv" + std::to_string(i),
                                         torch::nn::Conv2d(torch::nn::Conv2dOptions(enc[i], enc[i + 1], 3).stride(2).padding(1))));
    enc_films_.push_back(register_module("enc_film" + std::to_string(i), torch::nn::Linear(kPose, 2 * enc[i + 1])));
  }
  enc_head_ = register_module("enc_head", torch::nn::Linear(128 * 7 * 7, 2 * kLatent));
  dec_input_ = register_module("dec_input", torch::nn::Linear(kPose, 256 * 4 * 4));
  const int64_t dec[] = {256, 128, 64, 32, 32, 3};
  for (int i = 0; i < 5; ++i) {
    dec_convs_.push_back(register_module("dec_conv" + std::to_string(i),
                                         torch::nn::Conv2d(torch::nn::Conv2dOptions(dec[i], dec[i + 1], 3).padding(1))));
    dec_films_.push_back(register_module("dec_film" + std::to_string(i), torch::nn::Linear(kPose + kLatent, 2 * dec[i + 1])));
  }
}

torch::Tensor ReferenceGqnImpl::act(const torch::Tensor& x) const { return F::leaky_relu(x, F::LeakyReLUFuncOptions().negative_slope(0.01)); }

DiagonalGaussian ReferenceGqnImpl::encode(const torch::Tensor& images, const torch::Tensor& poses) {
  const torch::Tensor e = torch::sin(enc_pose_->forward(poses));
  torch::Tensor h = enc_stem_->forward(images);
  for (std::size_t i = 0; i < enc_convs_.size(); ++i) h = act(film(enc_convs_[i]->forward(h), enc_films_[i], e));
  const torch::Tensor out = enc_head_->forward(h.flatten(1));
  return DiagonalGaussian(out.narrow(1, 0, kLatent), F::softplus(out.narrow(1, kLatent, kLatent)) + 1e-6);
}

torch::Tensor ReferenceGqnImpl::decode(const torch::Tensor& latent, const torch::Tensor& poses) {
  const torch::Tensor e = torch::sin(dec_pose_->forward(poses));
  const torch::Tensor c = torch::cat({e, latent}, 1);
  torch::Tensor h = act(dec_input_->forward(e)).reshape({-1, 256, 4, 4});
  auto up = [](const torch::Tensor& x) {
    return F::interpolate(x, F::InterpolateFuncOptions().scale_factor(std::vector<double>{2.0, 2.0}).mode(torch::kBilinear).align_corners(false));
  };
  // Upsample before every convolution but the fourth (32 -> 32), as the reference.
  for (std::size_t i = 0; i < dec_convs_.size(); ++i) {
    if (i != 3) h = up(h);
    h = act(film(dec_convs_[i]->forward(h), dec_films_[i], c));
  }
  return torch::sigmoid(h.narrow(2, 0, 56).narrow(3, 0, 56));
}

}  // namespace haif::models
