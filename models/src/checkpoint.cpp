#include "haif/models/checkpoint.hpp"

#include <sstream>

#include "haif/core/error.hpp"
#include "haif/core/files.hpp"

namespace haif::models {
namespace {

std::string read_string(torch::serialize::InputArchive& archive, const char* key) {
  c10::IValue value;
  archive.read(key, value);
  if (!value.isString()) throw Error(std::string("entry ") + key + " is not a string");
  return value.toStringRef();
}

}  // namespace

std::string first_line(const std::string& text) {
  const std::string line = text.substr(0, text.find('\n'));
  return line.size() > 160 ? line.substr(0, 160) + "..." : line;
}

void save_ego_checkpoint(const std::string& path, EgocentricModel& model, torch::optim::Optimizer* optimizer,
                         int64_t step, const nlohmann::json& run) {
  torch::serialize::OutputArchive archive;
  archive.write("haif_kind", c10::IValue(std::string(kEgoCheckpointKind)));
  archive.write("model_config", c10::IValue(model->config().to_json().dump()));
  archive.write("step", c10::IValue(step));
  archive.write("run", c10::IValue(run.dump()));
  torch::serialize::OutputArchive weights;
  model->save(weights);
  archive.write("model", weights);
  archive.write("has_optimizer", c10::IValue(optimizer != nullptr));
  if (optimizer != nullptr) {
    torch::serialize::OutputArchive state;
    optimizer->save(state);
    archive.write("optimizer", state);
  }
  std::ostringstream stream;
  archive.save_to(stream);
  write_file_atomic(path, stream.str());
}

EgoCheckpoint load_ego_checkpoint(const std::string& path) {
  const std::string bytes = read_file(path);  // FormatError when missing
  EgoCheckpoint out;
  out.archive = std::make_shared<torch::serialize::InputArchive>();
  try {
    std::istringstream stream(bytes);
    out.archive->load_from(stream);
  } catch (const std::exception&) {
    throw FormatError(path + ": not a readable checkpoint (truncated or not a LibTorch archive)");
  }
  try {
    const std::string kind = read_string(*out.archive, "haif_kind");
    if (kind != kEgoCheckpointKind) throw FormatError(path + ": a \"" + kind + "\" file, not an egocentric-model checkpoint");
    const EgoModelConfig config = EgoModelConfig::from_json(nlohmann::json::parse(read_string(*out.archive, "model_config")), "model");
    c10::IValue step, has_optimizer;
    out.archive->read("step", step);
    out.archive->read("has_optimizer", has_optimizer);
    out.step = step.toInt();
    out.has_optimizer = has_optimizer.toBool();
    out.run = nlohmann::json::parse(read_string(*out.archive, "run"));
    out.model = EgocentricModel(config);
    torch::serialize::InputArchive weights;
    out.archive->read("model", weights);
    out.model->load(weights);
  } catch (const FormatError&) {
    throw;
  } catch (const std::exception& e) {
    throw FormatError(path + ": not an egocentric-model checkpoint (" + first_line(e.what()) + ")");
  }
  return out;
}

void restore_optimizer(const EgoCheckpoint& checkpoint, torch::optim::Optimizer& optimizer, const std::string& path) {
  if (!checkpoint.has_optimizer) throw FormatError(path + ": holds no optimizer state (a shipped model, not a run checkpoint)");
  try {
    torch::serialize::InputArchive state;
    checkpoint.archive->read("optimizer", state);
    optimizer.load(state);
  } catch (const std::exception& e) {
    throw FormatError(path + ": optimizer state does not match (" + first_line(e.what()) + ")");
  }
}

}  // namespace haif::models
