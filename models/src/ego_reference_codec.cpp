// The reference architecture (REFERENCE.md §3.1): three stride-2 3x3 convolutions and their
// mirrored decoder, which upsamples by nearest neighbour before each convolution.
#include "ego_view_codec.hpp"

namespace haif::models {
namespace {

torch::Tensor upsample2(const torch::Tensor& x) {
  return torch::nn::functional::interpolate(
      x, torch::nn::functional::InterpolateFuncOptions().scale_factor(std::vector<double>{2.0, 2.0}).mode(torch::kNearest));
}

class ReferenceCodec final : public EgoViewCodec {
 public:
  ReferenceCodec(const std::vector<int>& channels, torch::nn::Module& owner, Activation act) : channels_(channels), act_(std::move(act)) {
    enc1_ = owner.register_module("enc1", conv3x3(3, channels_[0], 2));
    enc2_ = owner.register_module("enc2", conv3x3(channels_[0], channels_[1], 2));
    enc3_ = owner.register_module("enc3", conv3x3(channels_[1], channels_[2], 2));
  }

  int64_t feature_size() const override { return channels_[2] * kViewGridTiles * kViewGridTiles; }

  torch::Tensor encode(const torch::Tensor& images) override {
    return act_(enc3_->forward(act_(enc2_->forward(act_(enc1_->forward(images)))))).flatten(1);
  }

  torch::Tensor decode(const torch::Tensor& features) override {
    torch::Tensor x = features.view({-1, channels_[2], kViewGridTiles, kViewGridTiles});
    x = act_(dec_conv1_->forward(upsample2(x)));
    x = act_(dec_conv2_->forward(upsample2(x)));
    return dec_conv3_->forward(upsample2(x));
  }

  void register_decoder(torch::nn::Module& owner) override {
    dec_conv1_ = owner.register_module("dec_conv1", conv3x3(channels_[2], channels_[1], 1));
    dec_conv2_ = owner.register_module("dec_conv2", conv3x3(channels_[1], channels_[0], 1));
    dec_conv3_ = owner.register_module("dec_conv3", conv3x3(channels_[0], 3, 1));
  }

 private:
  std::vector<int> channels_;
  Activation act_;
  torch::nn::Conv2d enc1_{nullptr}, enc2_{nullptr}, enc3_{nullptr};
  torch::nn::Conv2d dec_conv1_{nullptr}, dec_conv2_{nullptr}, dec_conv3_{nullptr};
};

}  // namespace

std::unique_ptr<EgoViewCodec> make_reference_codec(const std::vector<int>& channels, torch::nn::Module& owner, EgoViewCodec::Activation act) {
  return std::make_unique<ReferenceCodec>(channels, owner, std::move(act));
}

}  // namespace haif::models
