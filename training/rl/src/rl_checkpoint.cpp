#include "rl_checkpoint.hpp"

#include <map>
#include <sstream>

#include "haif/core/error.hpp"
#include "haif/core/files.hpp"
#include "haif/models/checkpoint.hpp"

namespace haif::rl {
namespace {

constexpr const char* kKind = "haif.rl_checkpoint.v1";

// LibTorch replaces a parameter by a saved tensor of another shape without complaint: compare
// the shapes, so that a file of another net size fails here and not in the first forward pass.
void read_module(torch::serialize::InputArchive& archive, const char* key, torch::nn::Module& module, const std::string& path) {
  std::map<std::string, std::vector<int64_t>> expected;
  for (const auto& item : module.named_parameters()) expected[item.key()] = item.value().sizes().vec();
  torch::serialize::InputArchive part;
  archive.read(key, part);
  module.load(part);
  for (const auto& item : module.named_parameters()) {
    if (item.value().sizes().vec() != expected[item.key()]) {
      throw FormatError(path + ": " + key + " weights of another layout (" + item.key() + " has shape " +
                        c10::str(item.value().sizes()) + ", the config makes " + c10::str(c10::IntArrayRef(expected[item.key()])) + ")");
    }
  }
}

void write_module(torch::serialize::OutputArchive& archive, const char* key, torch::nn::Module& module) {
  torch::serialize::OutputArchive part;
  module.save(part);
  archive.write(key, part);
}

}  // namespace

RlModels make_models(const RlConfig& config) {
  RlModels m;
  m.policy = PolicyNet(config.net);
  m.bonus = make_embedding_bonus(config);
  return m;
}

void save_rl_checkpoint(const std::string& path, const RlConfig& config, RlModels& models, const RlOptimizers& optimizers,
                        std::int64_t step, const nlohmann::json& run, torch::serialize::OutputArchive* actor) {
  torch::serialize::OutputArchive archive;
  archive.write("haif_kind", c10::IValue(std::string(kKind)));
  archive.write("config", c10::IValue(config.to_json().dump()));
  archive.write("step", c10::IValue(step));
  archive.write("run", c10::IValue(run.dump()));
  write_module(archive, "policy", *models.policy);
  if (models.bonus) write_module(archive, "bonus", *models.bonus);
  if (models.explorer) write_module(archive, "explorer", *models.explorer);
  const bool with_optimizer = optimizers.policy != nullptr;
  archive.write("has_optimizer", c10::IValue(with_optimizer));
  if (with_optimizer) {
    torch::serialize::OutputArchive state;
    optimizers.policy->save(state);
    archive.write("optimizer", state);
    if (optimizers.bonus != nullptr) {
      torch::serialize::OutputArchive bonus_state;
      optimizers.bonus->save(bonus_state);
      archive.write("bonus_optimizer", bonus_state);
    }
  }
  if (actor != nullptr) archive.write("actor", *actor);
  std::ostringstream stream;
  archive.save_to(stream);
  write_file_atomic(path, stream.str());
}

RlCheckpoint load_rl_checkpoint(const std::string& path) {
  RlCheckpoint out;
  models::OpenedArchive opened = models::open_haif_archive(path, kKind, "an RL checkpoint", [&](torch::serialize::InputArchive& archive) {
    out.config = RlConfig::from_json(nlohmann::json::parse(models::read_archive_string(archive, "config")), path + ": config");
    out.models = make_models(out.config);
    read_module(archive, "policy", *out.models.policy, path);
    if (out.models.bonus) read_module(archive, "bonus", *out.models.bonus, path);
    if (!out.config.intrinsic.transfer_from.empty()) {
      out.models.explorer = PolicyNet(out.config.net);
      read_module(archive, "explorer", *out.models.explorer, path);
    }
  });
  out.archive = std::move(opened.archive);
  out.step = opened.step;
  out.has_optimizer = opened.has_optimizer;
  out.run = std::move(opened.run);
  return out;
}

void restore_rl_optimizers(const RlCheckpoint& checkpoint, const RlOptimizers& optimizers, const std::string& path) {
  if (!checkpoint.has_optimizer) throw FormatError(path + ": holds no optimizer state (a shipped policy, not a run checkpoint)");
  try {
    torch::serialize::InputArchive state;
    checkpoint.archive->read("optimizer", state);
    optimizers.policy->load(state);
    if (optimizers.bonus != nullptr) {
      torch::serialize::InputArchive bonus_state;
      checkpoint.archive->read("bonus_optimizer", bonus_state);
      optimizers.bonus->load(bonus_state);
    }
  } catch (const std::exception& e) {
    throw FormatError(path + ": optimizer state does not match (" + models::first_line(e.what()) + ")");
  }
}

}  // namespace haif::rl
