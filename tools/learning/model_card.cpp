#include "model_card.hpp"

#include <cstdio>
#include <filesystem>

#include "haif/core/error.hpp"
#include "haif/core/files.hpp"
#include "haif/core/hash.hpp"

namespace haif::tools {

std::string portable_path(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code error;
  const fs::path absolute = fs::weakly_canonical(fs::absolute(path), error);
  const fs::path here = fs::weakly_canonical(fs::current_path(), error);
  const fs::path relative = absolute.lexically_relative(here);
  if (!error && !relative.empty() && *relative.begin() != "..") return relative.generic_string();
  const fs::path name = absolute.filename().empty() ? absolute.parent_path().filename() : absolute.filename();
  return name.generic_string();
}

namespace {

// Rewrites the path-valued `key` of `object` (when a string) with portable_path.
void make_portable(nlohmann::json& object, const char* key) {
  if (object.is_object() && object.contains(key) && object[key].is_string()) object[key] = portable_path(object[key].get<std::string>());
}

}  // namespace

void ship_weights(const ShippedRun& shipped, const nlohmann::json& measured, const std::vector<std::string>& headline,
                  const std::string& out, const std::string& command, const std::string& export_command) {
  const std::string bytes = read_file(shipped.final_path);
  if (bytes.size() > 20u * 1024u * 1024u) {
    throw Error(shipped.final_path + ": " + std::to_string(bytes.size()) + " bytes, over the 20 MB limit for shipped weights");
  }
  const std::string sha256 = sha256_hex(bytes);
  const std::string evaluated = measured.value("checkpoint_sha256", std::string());
  if (evaluated != sha256 || measured.value("checkpoint_step", -1LL) != shipped.step) {
    throw FormatError("the evaluation measured " + (evaluated.empty() ? std::string("unnamed bytes") : "sha256 " + evaluated.substr(0, 12)) +
                      " at step " + std::to_string(measured.value("checkpoint_step", -1LL)) + ", not " + shipped.final_path + " (sha256 " +
                      sha256.substr(0, 12) + ", step " + std::to_string(shipped.step) + "): evaluate that file with haif eval first");
  }
  nlohmann::json metrics = measured;
  make_portable(metrics, "checkpoint");
  make_portable(metrics, "data");
  nlohmann::json run = shipped.run;
  if (run.contains("data")) make_portable(run["data"], "dir");
  nlohmann::json card = {
      {"name", std::filesystem::path(out).filename().string()},
      {"kind", shipped.kind},
      {"sha256", sha256},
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
      {"exported_by", export_command},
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
