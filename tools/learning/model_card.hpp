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
// the card's top level. `metrics` must be an evaluation of exactly these bytes (its
// checkpoint_sha256 and checkpoint_step, as `haif eval ego|place --out` record them), else a
// FormatError and nothing is written. Paths in the card are relative to the working directory
// (the repository, where the scripts run) or, outside it, just the file or folder name.
// `export_command` is the command line that made the card. Prints where both went.
void ship_weights(const ShippedRun& shipped, const nlohmann::json& metrics, const std::vector<std::string>& headline,
                  const std::string& out, const std::string& command, const std::string& export_command);

// `path` relative to the working directory when inside it, else its last component.
std::string portable_path(const std::string& path);

}  // namespace haif::tools
