#include "model_card.hpp"

#include <cstdio>
#include <filesystem>

#include "haif/core/error.hpp"
#include "haif/core/files.hpp"
#include "haif/core/hash.hpp"

namespace haif::tools {

void ship_weights(const ShippedRun& shipped, const nlohmann::json& metrics, const std::vector<std::string>& headline,
                  const std::string& out, const std::string& command) {
  const std::string bytes = read_file(shipped.final_path);
  if (bytes.size() > 20u * 1024u * 1024u) {
    throw Error(shipped.final_path + ": " + std::to_string(bytes.size()) + " bytes, over the 20 MB limit for shipped weights");
  }
  const nlohmann::json& run = shipped.run;
  nlohmann::json card = {
      {"name", std::filesystem::path(out).filename().string()},
      {"kind", shipped.kind},
      {"sha256", sha256_hex(bytes)},
      {"bytes", bytes.size()},
      {"step", shipped.step},
      {"model", run.value("model", nlohmann::json::object())},
      {"train", run.value("train", nlohmann::json::object())},
      {"data", run.value("data", nlohmann::json::object())},
      {"threads", run.value("threads", 0)},
      {"training_seconds", run.value("trained_seconds", 0.0)},
      {"validation", run.value("validation", nlohmann::json::object())},
      {"evaluation", metrics},
      {"reproduce", command},
  };
  for (const std::string& key : headline) card[key] = metrics.at(key);
  write_file_atomic(out, bytes);
  const auto dot = out.rfind('.');
  const std::string card_path = (dot == std::string::npos ? out : out.substr(0, dot)) + ".json";
  write_file_atomic(card_path, card.dump(2) + "\n");
  std::printf("weights: %s (%zu bytes, sha256 %s)\ncard:    %s\n", out.c_str(), bytes.size(), card["sha256"].get<std::string>().c_str(),
              card_path.c_str());
}

}  // namespace haif::tools
