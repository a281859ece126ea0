#include "haif/models/ego_config.hpp"

#include "haif/core/error.hpp"

namespace haif::models {

void EgoModelConfig::validate() const {
  require_config(latent >= 1 && latent <= 1024, "model.latent", "must be in 1..1024");
  require_config(lstm_hidden >= 1 && lstm_hidden <= 4096, "model.lstm_hidden", "must be in 1..4096");
  require_config(posterior_hidden >= 1 && posterior_hidden <= 4096, "model.posterior_hidden", "must be in 1..4096");
  require_config(decoder_hidden >= 1 && decoder_hidden <= 4096, "model.decoder_hidden", "must be in 1..4096");
  // 56 = 7 * 2^3: three halvings reach the 7x7 grid of view tiles exactly.
  require_config(architecture == "reference" || architecture == "tile", "model.architecture",
                 "must be \"reference\" or \"tile\", got \"" + architecture + "\"");
  const std::size_t widths = architecture == "reference" ? 3 : 2;
  require_config(channels.size() == widths, "model.channels",
                 "the " + architecture + " architecture takes exactly " + std::to_string(widths) + " widths");
  for (int c : channels) require_config(c >= 1 && c <= 512, "model.channels", "each width must be in 1..512");
  require_config(collision_hidden >= 2 && collision_hidden <= 1024, "model.collision_hidden", "must be in 2..1024");
  require_config(leaky_slope >= 0.0 && leaky_slope < 1.0, "model.leaky_slope", "must be in [0, 1)");
  require_config(min_std > 0.0 && min_std < 1.0, "model.min_std", "must be in (0, 1)");
  require_config(image_output == "leaky_relu" || image_output == "sigmoid", "model.image_output",
                 "must be \"leaky_relu\" or \"sigmoid\", got \"" + image_output + "\"");
  require_config(collision_output == "hardsigmoid" || collision_output == "sigmoid", "model.collision_output",
                 "must be \"hardsigmoid\" or \"sigmoid\", got \"" + collision_output + "\"");
}

EgoModelConfig EgoModelConfig::from_json(ConfigReader& reader) {
  EgoModelConfig c;
  reader.read("latent", c.latent);
  reader.read("lstm_hidden", c.lstm_hidden);
  reader.read("posterior_hidden", c.posterior_hidden);
  reader.read("decoder_hidden", c.decoder_hidden);
  reader.read("architecture", c.architecture);
  if (c.architecture == "tile" && !reader.has("channels")) c.channels = {32, 16};
  reader.read("channels", c.channels);
  reader.read("collision_hidden", c.collision_hidden);
  reader.read("leaky_slope", c.leaky_slope);
  reader.read("min_std", c.min_std);
  reader.read("image_output", c.image_output);
  reader.read("collision_output", c.collision_output);
  reader.finish();
  c.validate();
  return c;
}

EgoModelConfig EgoModelConfig::from_json(const nlohmann::json& object, const std::string& where) {
  ConfigReader reader(object, where);
  return from_json(reader);
}

nlohmann::json EgoModelConfig::to_json() const {
  return {{"latent", latent},
          {"lstm_hidden", lstm_hidden},
          {"posterior_hidden", posterior_hidden},
          {"decoder_hidden", decoder_hidden},
          {"architecture", architecture},
          {"channels", channels},
          {"collision_hidden", collision_hidden},
          {"leaky_slope", leaky_slope},
          {"min_std", min_std},
          {"image_output", image_output},
          {"collision_output", collision_output}};
}

}  // namespace haif::models
