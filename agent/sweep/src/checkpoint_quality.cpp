#include "haif/sweep/checkpoint_quality.hpp"

#include <filesystem>

#include "haif/core/config.hpp"
#include "haif/core/hash.hpp"

namespace haif::sweep {
namespace {

std::optional<double> ego_error(const nlohmann::json& card) {
  if (!card.contains("mse_ratio_5") || !card["mse_ratio_5"].is_number()) return std::nullopt;
  return card["mse_ratio_5"].get<double>();
}

std::optional<double> allo_error(const nlohmann::json& card) {
  if (!card.contains("mse_unvisited_after_3") || !card["mse_unvisited_after_3"].is_object()) return std::nullopt;
  double sum = 0.0;
  int widths = 0;
  for (const auto& item : card["mse_unvisited_after_3"].items()) {
    if (!item.value().is_number()) return std::nullopt;
    sum += item.value().get<double>();
    ++widths;
  }
  if (widths == 0) return std::nullopt;
  return sum / widths;
}

ModelQuality read_card(const std::string& weights, std::optional<double> (*headline)(const nlohmann::json&)) {
  ModelQuality q;
  q.weights = weights;
  const std::string card_path = std::filesystem::path(weights).replace_extension(".json").string();
  if (!std::filesystem::is_regular_file(card_path)) {
    q.problem = "no model card " + card_path;
    return q;
  }
  nlohmann::json card;
  try {
    card = load_json_file(card_path);
  } catch (const std::exception& e) {
    q.problem = e.what();
    return q;
  }
  if (!card.is_object()) {
    q.problem = card_path + ": not a model card";
    return q;
  }
  if (!std::filesystem::is_regular_file(weights) || card.value("sha256", "") != sha256_file_hex(weights)) {
    q.problem = card_path + ": its sha256 is not that of " + weights;
    return q;
  }
  q.step = card.contains("step") && card["step"].is_number_integer() ? card["step"].get<long long>() : -1;
  q.error = headline(card);
  if (!q.error) q.problem = card_path + ": no quality figure in the card";
  return q;
}

}  // namespace

std::map<std::string, CheckpointQuality> checkpoint_qualities(const SweepPlan& plan) {
  std::map<std::string, CheckpointQuality> out;
  for (const auto& run : plan.runs) {
    std::string name;
    for (const auto& [column, value] : run.labels) {
      if (column == "checkpoint") name = value;
    }
    if (name.empty() || out.count(name)) continue;
    const nlohmann::json& options = run.execution.contains("options") ? run.execution["options"] : nlohmann::json::object();
    if (!options.contains("checkpoint_ego") || !options.contains("checkpoint_allo")) continue;
    out[name] = {read_card(options["checkpoint_ego"].get<std::string>(), ego_error),
                 read_card(options["checkpoint_allo"].get<std::string>(), allo_error)};
  }
  return out;
}

}  // namespace haif::sweep
