#pragma once
// Hyper-parameters of the allocentric (place) model. The default "tile_map" architecture is
// haif's tile-aligned GQN (docs/ALLOCENTRIC_MODEL.md): the latent of a place is a grid of
// per-cell Gaussians in the frame of the place's first pose, every view is evidence about the 49
// cells it shows, and a view is rendered by reading the decoded room at those cells.
#include <string>

#include <nlohmann/json.hpp>

#include "haif/core/config.hpp"

namespace haif::models {

struct AlloModelConfig {
  std::string architecture = "tile_map";
  // Side of the latent grid, centred on the place's first pose. 27 cells reach every cell a view
  // shows from anywhere inside a room of up to 8 tiles (7 cells to the wall, 6 ahead).
  int grid = 27;
  int cell_latent = 4;        // Gaussian dimensions per cell
  int encoder_channels = 32;  // per-tile features of a view
  int map_channels = 32;      // hidden width of the room decoder (runs once per belief)
  int room_features = 16;     // per-cell features the views are rendered from
  int descriptor = 32;        // pooled room summary: the place descriptor and a FiLM input
  int decoder_channels = 32;  // per-tile width of the view renderer
  int pose_encoding = 9;      // sin(W p), W: 3 -> pose_encoding (REFERENCE.md §4.1)
  double variance_floor = 0.01;  // each factor's variance is floored before a product (§9)
  double min_std = 1e-3;         // added to softplus(std) of a view's evidence
  double leaky_slope = 0.01;

  int cells() const { return grid * grid; }
  void validate() const;
  static AlloModelConfig from_json(const nlohmann::json& object, const std::string& where = "model");
  nlohmann::json to_json() const;
};

}  // namespace haif::models
