#pragma once
// Hyper-parameters of the egocentric model. Defaults are the reference architecture
// (REFERENCE.md §3.1, 1,224,260 parameters); every change is a named, documented variant
// (docs/EGOCENTRIC_MODEL.md).
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "haif/core/config.hpp"

namespace haif::models {

struct EgoModelConfig {
  int latent = 32;              // size of the state s
  int lstm_hidden = 256;        // prior LSTMCell width
  int posterior_hidden = 256;   // posterior MLP width
  int decoder_hidden = 256;     // image decoder's first linear layer
  // "reference": three stride-2 3x3 convolutions (channels) and their mirrored, upsampling
  // decoder. "tile": the view is a 7x7 grid of 8x8 tiles, so an 8x8 stride-8 convolution reads
  // each tile into channels[0] features, a 1x1 convolution mixes them to channels[1], and the
  // decoder writes each tile back with an 8x8 stride-8 transposed convolution: a fraction of the
  // cost, aligned with the data (docs/EGOCENTRIC_MODEL.md).
  std::string architecture = "reference";
  std::vector<int> channels = {8, 16, 32};  // reference: 3 widths; tile: 2 widths
  int collision_hidden = 16;    // collision head widths 16 -> 8 -> 1, as the reference
  double leaky_slope = 0.02;    // LeakyReLU negative slope
  double min_std = 1e-6;        // added to softplus(std) of prior and posterior
  // "leaky_relu" (reference: unbounded output) or "sigmoid" (variant: views stay in [0, 1]).
  std::string image_output = "leaky_relu";
  // "hardsigmoid" (reference) or "sigmoid" (variant: never saturates, so never loses its gradient).
  std::string collision_output = "hardsigmoid";

  void validate() const;
  static EgoModelConfig from_json(ConfigReader& reader);
  static EgoModelConfig from_json(const nlohmann::json& object, const std::string& where = "model");
  nlohmann::json to_json() const;
};

}  // namespace haif::models
