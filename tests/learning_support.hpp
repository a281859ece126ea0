#pragma once
// Helpers shared by the model and trainer suites.
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "haif/models/allo_config.hpp"

namespace haif::test {

// A small allocentric model: fast enough for unit tests, the default architecture otherwise.
inline models::AlloModelConfig tiny_allo_model() {
  models::AlloModelConfig c;
  c.grid = 15;
  c.cell_latent = 2;
  c.encoder_channels = 8;
  c.map_channels = 8;
  c.room_features = 8;
  c.descriptor = 8;
  c.decoder_channels = 8;
  return c;
}

// The "training" records of RUN/metrics.jsonl, in order.
inline std::vector<nlohmann::json> training_records(const std::string& run) {
  std::vector<nlohmann::json> out;
  std::ifstream in(run + "/metrics.jsonl");
  for (std::string line; std::getline(in, line);) {
    const auto record = nlohmann::json::parse(line);
    if (record["split"] == "training") out.push_back(record);
  }
  return out;
}

}  // namespace haif::test
