#pragma once
// Hyper-parameters of the view reader (docs/VIEW_READER.md): a 56x56 view is a 7x7 grid of 8x8
// tiles, so an 8x8 stride-8 convolution reads each tile, 3x3 convolutions at the tile grid let a
// cell's reading depend on its neighbours (occlusion, a patch over one tile), and 1x1 heads name
// each cell's object and its floor colour.
#include <string>

#include <nlohmann/json.hpp>

namespace haif::models {

struct ViewReaderConfig {
  int channels = 48;       // per-tile features
  int context_layers = 2;  // 3x3 convolutions at the tile grid

  void validate() const;
  static ViewReaderConfig from_json(const nlohmann::json& object, const std::string& where = "model");
  nlohmann::json to_json() const;
};

}  // namespace haif::models
