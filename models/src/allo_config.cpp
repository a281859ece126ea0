#include "haif/models/allo_config.hpp"

#include "haif/core/error.hpp"

namespace haif::models {

void AlloModelConfig::validate() const {
  require_config(architecture == "tile_map", "model.architecture", "must be \"tile_map\", got \"" + architecture + "\"");
  // Odd, so that the first pose sits on the centre cell.
  require_config(grid >= 7 && grid <= 63 && grid % 2 == 1, "model.grid", "must be odd and in 7..63");
  require_config(cell_latent >= 1 && cell_latent <= 64, "model.cell_latent", "must be in 1..64");
  for (const auto& [name, value] : {std::pair{"encoder_channels", encoder_channels}, std::pair{"map_channels", map_channels},
                                    std::pair{"room_features", room_features}, std::pair{"descriptor", descriptor},
                                    std::pair{"decoder_channels", decoder_channels}, std::pair{"pose_encoding", pose_encoding}}) {
    require_config(value >= 1 && value <= 512, std::string("model.") + name, "must be in 1..512");
  }
  require_config(variance_floor > 0.0 && variance_floor < 1.0, "model.variance_floor", "must be in (0, 1)");
  require_config(min_std > 0.0 && min_std < 1.0, "model.min_std", "must be in (0, 1)");
  require_config(leaky_slope >= 0.0 && leaky_slope < 1.0, "model.leaky_slope", "must be in [0, 1)");
}

AlloModelConfig AlloModelConfig::from_json(const nlohmann::json& object, const std::string& where) {
  AlloModelConfig c;
  ConfigReader r(object, where);
  r.read("architecture", c.architecture);
  r.read("grid", c.grid);
  r.read("cell_latent", c.cell_latent);
  r.read("encoder_channels", c.encoder_channels);
  r.read("map_channels", c.map_channels);
  r.read("room_features", c.room_features);
  r.read("descriptor", c.descriptor);
  r.read("decoder_channels", c.decoder_channels);
  r.read("pose_encoding", c.pose_encoding);
  r.read("variance_floor", c.variance_floor);
  r.read("min_std", c.min_std);
  r.read("leaky_slope", c.leaky_slope);
  r.finish();
  c.validate();
  return c;
}

nlohmann::json AlloModelConfig::to_json() const {
  return {{"architecture", architecture}, {"grid", grid}, {"cell_latent", cell_latent},
          {"encoder_channels", encoder_channels}, {"map_channels", map_channels}, {"room_features", room_features},
          {"descriptor", descriptor}, {"decoder_channels", decoder_channels}, {"pose_encoding", pose_encoding},
          {"variance_floor", variance_floor}, {"min_std", min_std}, {"leaky_slope", leaky_slope}};
}

}  // namespace haif::models
