// The "tile" architecture: the view is a 7x7 grid of 8x8 tiles, so an 8x8 stride-8 convolution
// reads each tile, a 1x1 convolution mixes its features, and an 8x8 stride-8 transposed
// convolution draws each tile back (docs/EGOCENTRIC_MODEL.md).
#include "ego_view_codec.hpp"

namespace haif::models {
namespace {

class TileCodec final : public EgoViewCodec {
 public:
  TileCodec(const std::vector<int>& channels, torch::nn::Module& owner, Activation act) : channels_(channels), act_(std::move(act)) {
    enc1_ = owner.register_module("enc1", torch::nn::Conv2d(torch::nn::Conv2dOptions(3, channels_[0], 8).stride(8)));
    enc2_ = owner.register_module("enc2", torch::nn::Conv2d(torch::nn::Conv2dOptions(channels_[0], channels_[1], 1)));
  }

  int64_t feature_size() const override { return channels_[1] * kViewGridTiles * kViewGridTiles; }

  torch::Tensor encode(const torch::Tensor& images) override { return act_(enc2_->forward(act_(enc1_->forward(images)))).flatten(1); }

  torch::Tensor decode(const torch::Tensor& features) override {
    const torch::Tensor x = features.view({-1, channels_[1], kViewGridTiles, kViewGridTiles});
    return tile_out_->forward(act_(dec_conv1_->forward(x)));
  }

  void register_decoder(torch::nn::Module& owner) override {
    // A 3x3 neighbourhood at the tile grid lets a tile's content depend on its neighbours
    // (occlusion, the agent's cell) before each tile is drawn.
    dec_conv1_ = owner.register_module("dec_conv1", conv3x3(channels_[1], channels_[0], 1));
    tile_out_ = owner.register_module("tile_out", torch::nn::ConvTranspose2d(torch::nn::ConvTranspose2dOptions(channels_[0], 3, 8).stride(8)));
  }

 private:
  std::vector<int> channels_;
  Activation act_;
  torch::nn::Conv2d enc1_{nullptr}, enc2_{nullptr};
  torch::nn::Conv2d dec_conv1_{nullptr};
  torch::nn::ConvTranspose2d tile_out_{nullptr};
};

}  // namespace

std::unique_ptr<EgoViewCodec> make_tile_codec(const std::vector<int>& channels, torch::nn::Module& owner, EgoViewCodec::Activation act) {
  return std::make_unique<TileCodec>(channels, owner, std::move(act));
}

}  // namespace haif::models
