#pragma once
// The egocentric model's view encoder and decoder, one class per architecture
// (EgoModelConfig::architecture). A codec is not a module of its own: it registers its layers on
// the model under their historic names (enc1, dec_conv1, ...), so that every checkpoint keeps
// loading and the parameters keep their order (encoder after the prior, decoder after dec2).
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include <torch/torch.h>

#include "haif/models/ego_config.hpp"

namespace haif::models {

inline constexpr int64_t kViewGridTiles = 7;  // the 56-pixel view as 7x7 tiles of 8 pixels

class EgoViewCodec {
 public:
  using Activation = std::function<torch::Tensor(const torch::Tensor&)>;
  virtual ~EgoViewCodec() = default;
  // Width of the features the encoder gives and the decoder takes (a 7x7 grid of channels).
  virtual int64_t feature_size() const = 0;
  virtual torch::Tensor encode(const torch::Tensor& images) = 0;   // [N, 3, 56, 56] -> [N, features]
  virtual torch::Tensor decode(const torch::Tensor& features) = 0;  // [N, features] -> [N, 3, 56, 56], before the output
  // Registers the decoder's layers; called by the model after its dec2 layer.
  virtual void register_decoder(torch::nn::Module& owner) = 0;
};

// Registers the encoder's layers on `owner` now, the decoder's on register_decoder.
std::unique_ptr<EgoViewCodec> make_view_codec(const EgoModelConfig& config, torch::nn::Module& owner, EgoViewCodec::Activation act);

// The building block both codecs use: a 3x3 convolution that keeps the size at stride 1.
torch::nn::Conv2d conv3x3(int in, int out, int stride);

// One per architecture (ego_reference_codec.cpp, ego_tile_codec.cpp).
std::unique_ptr<EgoViewCodec> make_reference_codec(const std::vector<int>& channels, torch::nn::Module& owner, EgoViewCodec::Activation act);
std::unique_ptr<EgoViewCodec> make_tile_codec(const std::vector<int>& channels, torch::nn::Module& owner, EgoViewCodec::Activation act);

}  // namespace haif::models
