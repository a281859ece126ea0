#pragma once
// Shipping a finished run: the weights copied to weights/ and a JSON model card beside them
// (config, data, training time, metrics, sha256), both written atomically.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace haif::tools {

struct ShippedRun {
  std::string final_path;  // RUN/final.pt, already checked to be a checkpoint of `kind`
  std::string kind;        // "egocentric", "allocentric"
  long long step = 0;
  nlohmann::json run;      // the checkpoint's run record
};

// Writes `out` and its card (`out` with .json); the headline keys of `metrics` are repeated at
// the card's top level. Prints where both went.
void ship_weights(const ShippedRun& shipped, const nlohmann::json& metrics, const std::vector<std::string>& headline,
                  const std::string& out, const std::string& command);

}  // namespace haif::tools
