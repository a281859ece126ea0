#include "haif/models/checkpoint.hpp"

#include "haif/models/allo_checkpoint.hpp"
#include "haif/models/torch_archive.hpp"

#include <map>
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

namespace {

void save_archive(const std::string& path, const char* kind, const nlohmann::json& model_config, torch::nn::Module& model,
                  torch::optim::Optimizer* optimizer, int64_t step, const nlohmann::json& run) {
  torch::serialize::OutputArchive archive;
  archive.write("haif_kind", c10::IValue(std::string(kind)));
  archive.write("model_config", c10::IValue(model_config.dump()));
  archive.write("step", c10::IValue(step));
  archive.write("run", c10::IValue(run.dump()));
  torch::serialize::OutputArchive weights;
  model.save(weights);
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

// Opens the archive and checks its kind; the caller reads the model.
template <typename Checkpoint>
nlohmann::json open_archive(const std::string& path, const char* kind, const char* what, Checkpoint& out) {
  const std::string bytes = read_file(path);  // FormatError when missing
  check_archive_code(bytes, path);  // LibTorch's importer crashes on some crafted class records
  out.archive = std::make_shared<torch::serialize::InputArchive>();
  try {
    std::istringstream stream(bytes);
    out.archive->load_from(stream);
  } catch (const std::exception&) {
    throw FormatError(path + ": not a readable checkpoint (truncated or not a LibTorch archive)");
  }
  try {
    const std::string found = read_string(*out.archive, "haif_kind");
    if (found != kind) throw FormatError(path + ": a \"" + found + "\" file, not " + what);
    c10::IValue step, has_optimizer;
    out.archive->read("step", step);
    out.archive->read("has_optimizer", has_optimizer);
    out.step = step.toInt();
    out.has_optimizer = has_optimizer.toBool();
    out.run = nlohmann::json::parse(read_string(*out.archive, "run"));
    return nlohmann::json::parse(read_string(*out.archive, "model_config"));
  } catch (const FormatError&) {
    throw;
  } catch (const std::exception& e) {
    throw FormatError(path + ": not " + std::string(what) + " (" + first_line(e.what()) + ")");
  }
}

void load_optimizer(torch::serialize::InputArchive& archive, bool has_optimizer, torch::optim::Optimizer& optimizer,
                    const std::string& path) {
  if (!has_optimizer) throw FormatError(path + ": holds no optimizer state (a shipped model, not a run checkpoint)");
  try {
    torch::serialize::InputArchive state;
    archive.read("optimizer", state);
    optimizer.load(state);
  } catch (const std::exception& e) {
    throw FormatError(path + ": optimizer state does not match (" + first_line(e.what()) + ")");
  }
}

// Reads the weights into `model`. LibTorch replaces a parameter by a saved tensor of another
// shape without complaint, so the shapes are compared first: a checkpoint of an older layout
// must fail here, not with a matrix error in the first forward pass.
void read_weights(torch::serialize::InputArchive& archive, torch::nn::Module& model, const std::string& path) {
  std::vector<std::pair<std::string, std::vector<int64_t>>> expected;
  for (const auto& item : model.named_parameters()) expected.emplace_back(item.key(), item.value().sizes().vec());
  for (const auto& item : model.named_buffers()) expected.emplace_back(item.key(), item.value().sizes().vec());
  torch::serialize::InputArchive weights;
  archive.read("model", weights);
  model.load(weights);
  auto shapes = [&] {
    std::map<std::string, std::vector<int64_t>> now;
    for (const auto& item : model.named_parameters()) now[item.key()] = item.value().sizes().vec();
    for (const auto& item : model.named_buffers()) now[item.key()] = item.value().sizes().vec();
    return now;
  }();
  for (const auto& [name, shape] : expected) {
    if (shapes[name] != shape) {
      throw FormatError(path + ": weights of another model layout (" + name + " has shape " + c10::str(c10::IntArrayRef(shapes[name])) +
                        ", the config makes " + c10::str(c10::IntArrayRef(shape)) + ")");
    }
  }
}

}  // namespace

void save_ego_checkpoint(const std::string& path, EgocentricModel& model, torch::optim::Optimizer* optimizer,
                         int64_t step, const nlohmann::json& run) {
  save_archive(path, kEgoCheckpointKind, model->config().to_json(), *model, optimizer, step, run);
}

void save_allo_checkpoint(const std::string& path, AllocentricModel& model, torch::optim::Optimizer* optimizer,
                          int64_t step, const nlohmann::json& run) {
  save_archive(path, kAlloCheckpointKind, model->config().to_json(), *model, optimizer, step, run);
}

AlloCheckpoint load_allo_checkpoint(const std::string& path) {
  AlloCheckpoint out;
  const nlohmann::json config = open_archive(path, kAlloCheckpointKind, "an allocentric-model checkpoint", out);
  try {
    out.model = AllocentricModel(AlloModelConfig::from_json(config, "model"));
    read_weights(*out.archive, *out.model, path);
  } catch (const FormatError&) {
    throw;
  } catch (const std::exception& e) {
    throw FormatError(path + ": not an allocentric-model checkpoint (" + first_line(e.what()) + ")");
  }
  return out;
}

void restore_optimizer(const AlloCheckpoint& checkpoint, torch::optim::Optimizer& optimizer, const std::string& path) {
  load_optimizer(*checkpoint.archive, checkpoint.has_optimizer, optimizer, path);
}

EgoCheckpoint load_ego_checkpoint(const std::string& path) {
  EgoCheckpoint out;
  const nlohmann::json config = open_archive(path, kEgoCheckpointKind, "an egocentric-model checkpoint", out);
  try {
    out.model = EgocentricModel(EgoModelConfig::from_json(config, "model"));
    read_weights(*out.archive, *out.model, path);
  } catch (const FormatError&) {
    throw;
  } catch (const std::exception& e) {
    throw FormatError(path + ": not an egocentric-model checkpoint (" + first_line(e.what()) + ")");
  }
  return out;
}

void restore_optimizer(const EgoCheckpoint& checkpoint, torch::optim::Optimizer& optimizer, const std::string& path) {
  load_optimizer(*checkpoint.archive, checkpoint.has_optimizer, optimizer, path);
}

}  // namespace haif::models
