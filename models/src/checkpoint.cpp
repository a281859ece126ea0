#include "haif/models/checkpoint.hpp"
#include "haif/models/checkpoint_info.hpp"

#include "haif/models/torch_archive.hpp"

#include <map>
#include <sstream>

#include "haif/core/error.hpp"
#include "haif/core/files.hpp"

namespace haif::models {

std::string first_line(const std::string& text) {
  const std::string line = text.substr(0, text.find('\n'));
  return line.size() > 160 ? line.substr(0, 160) + "..." : line;
}

std::string read_archive_string(torch::serialize::InputArchive& archive, const char* key) {
  c10::IValue value;
  archive.read(key, value);
  if (!value.isString()) throw Error(std::string("entry ") + key + " is not a string");
  return value.toStringRef();
}

OpenedArchive open_haif_archive(const std::string& path, const std::string& kind, const std::string& what,
                                const std::function<void(torch::serialize::InputArchive&)>& read_rest) {
  const std::string bytes = read_file(path);  // FormatError when missing
  check_archive_code(bytes, path);
  OpenedArchive out;
  out.archive = std::make_shared<torch::serialize::InputArchive>();
  try {
    std::istringstream stream(bytes);
    out.archive->load_from(stream);
  } catch (const std::exception&) {
    throw FormatError(path + ": not a readable checkpoint (truncated or not a LibTorch archive)");
  }
  try {
    const std::string found = read_archive_string(*out.archive, "haif_kind");
    if (found != kind) throw FormatError(path + ": a \"" + found + "\" file, not " + what);
    c10::IValue step, has_optimizer;
    out.archive->read("step", step);
    out.archive->read("has_optimizer", has_optimizer);
    out.step = step.toInt();
    out.has_optimizer = has_optimizer.toBool();
    out.run = nlohmann::json::parse(read_archive_string(*out.archive, "run"));
    read_rest(*out.archive);
  } catch (const FormatError&) {
    throw;
  } catch (const std::exception& e) {
    throw FormatError(path + ": not " + what + " (" + first_line(e.what()) + ")");
  }
  return out;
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
  nlohmann::json model_config;
  OpenedArchive opened = open_haif_archive(path, kind, what, [&model_config](torch::serialize::InputArchive& archive) {
    model_config = nlohmann::json::parse(read_archive_string(archive, "model_config"));
  });
  out.archive = std::move(opened.archive);
  out.step = opened.step;
  out.has_optimizer = opened.has_optimizer;
  out.run = std::move(opened.run);
  return model_config;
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

// What each model's checkpoints are called: the tag in the file and the words of the errors.
template <typename Model>
struct CheckpointKind;
template <>
struct CheckpointKind<EgocentricModel> {
  static constexpr const char* tag = "haif.egocentric_checkpoint.v1";
  static constexpr const char* what = "an egocentric-model checkpoint";
};
template <>
struct CheckpointKind<AllocentricModel> {
  static constexpr const char* tag = "haif.allocentric_checkpoint.v1";
  static constexpr const char* what = "an allocentric-model checkpoint";
};
template <>
struct CheckpointKind<ViewReaderModel> {
  static constexpr const char* tag = "haif.view_reader_checkpoint.v1";
  static constexpr const char* what = "a view-reader checkpoint";
};

template <typename Model>
using ConfigOf = std::decay_t<decltype(std::declval<typename Model::ContainedType&>().config())>;

}  // namespace

template <typename Model>
void save_checkpoint(const std::string& path, Model& model, torch::optim::Optimizer* optimizer, int64_t step,
                     const nlohmann::json& run) {
  save_archive(path, CheckpointKind<Model>::tag, model->config().to_json(), *model, optimizer, step, run);
}

template <typename Model>
Checkpoint<Model> load_checkpoint(const std::string& path) {
  using Kind = CheckpointKind<Model>;
  Checkpoint<Model> out;
  const nlohmann::json config = open_archive(path, Kind::tag, Kind::what, out);
  try {
    out.model = Model(ConfigOf<Model>::from_json(config, "model"));
    read_weights(*out.archive, *out.model, path);
  } catch (const FormatError&) {
    throw;
  } catch (const std::exception& e) {
    throw FormatError(path + ": not " + std::string(Kind::what) + " (" + first_line(e.what()) + ")");
  }
  return out;
}

template <typename Model>
void restore_optimizer(const Checkpoint<Model>& checkpoint, torch::optim::Optimizer& optimizer, const std::string& path) {
  load_optimizer(*checkpoint.archive, checkpoint.has_optimizer, optimizer, path);
}

#define HAIF_INSTANTIATE_CHECKPOINT(Model)                                                                                 \
  template void save_checkpoint<Model>(const std::string&, Model&, torch::optim::Optimizer*, int64_t, const nlohmann::json&); \
  template Checkpoint<Model> load_checkpoint<Model>(const std::string&);                                                  \
  template void restore_optimizer<Model>(const Checkpoint<Model>&, torch::optim::Optimizer&, const std::string&);
HAIF_INSTANTIATE_CHECKPOINT(EgocentricModel)
HAIF_INSTANTIATE_CHECKPOINT(AllocentricModel)
HAIF_INSTANTIATE_CHECKPOINT(ViewReaderModel)

CheckpointInfo check_checkpoint(const std::string& path, ModelKind kind) {
  auto info = [](const auto& checkpoint) { return CheckpointInfo{checkpoint.step, checkpoint.run}; };
  switch (kind) {
    case ModelKind::egocentric: return info(load_checkpoint<EgocentricModel>(path));
    case ModelKind::allocentric: return info(load_checkpoint<AllocentricModel>(path));
    case ModelKind::view_reader: return info(load_checkpoint<ViewReaderModel>(path));
  }
  throw Error("unknown model kind");
}

}  // namespace haif::models
