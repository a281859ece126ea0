#include "haif/models/view_reader.hpp"

#include <algorithm>
#include <cmath>

#include "haif/core/config.hpp"
#include "haif/core/error.hpp"
#include "haif/env/observation.hpp"
#include "haif/models/checkpoint.hpp"
#include "haif/models/view_reader_model.hpp"

namespace haif::models {

void ViewReaderConfig::validate() const {
  require_config(channels >= 1 && channels <= 512, "model.channels", "must be in 1..512");
  require_config(context_layers >= 0 && context_layers <= 8, "model.context_layers", "must be in 0..8");
}

ViewReaderConfig ViewReaderConfig::from_json(const nlohmann::json& object, const std::string& where) {
  ViewReaderConfig c;
  ConfigReader r(object, where);
  r.read("channels", c.channels);
  r.read("context_layers", c.context_layers);
  r.finish();
  c.validate();
  return c;
}

nlohmann::json ViewReaderConfig::to_json() const { return {{"channels", channels}, {"context_layers", context_layers}}; }

int view_reader_class(env::Object object) {
  const auto* it = std::find(kViewReaderObjects.begin(), kViewReaderObjects.end(), object);
  return it == kViewReaderObjects.end() ? -1 : static_cast<int>(it - kViewReaderObjects.begin());
}

ViewReaderModelImpl::ViewReaderModelImpl(const ViewReaderConfig& config) : config_(config) {
  config_.validate();
  const int c = config_.channels;
  tile_ = register_module("tile", torch::nn::Conv2d(torch::nn::Conv2dOptions(3, c, env::kTilePixels).stride(env::kTilePixels)));
  for (int k = 0; k < config_.context_layers; ++k) {
    context_.push_back(register_module("context" + std::to_string(k), torch::nn::Conv2d(torch::nn::Conv2dOptions(c, c, 3).padding(1))));
  }
  objects_ = register_module("objects", torch::nn::Conv2d(torch::nn::Conv2dOptions(c, static_cast<int64_t>(kViewReaderObjects.size()), 1)));
  colours_ = register_module("colours", torch::nn::Conv2d(torch::nn::Conv2dOptions(c, 3, 1)));
}

ViewReaderOutput ViewReaderModelImpl::forward(const torch::Tensor& images) {
  torch::Tensor x = torch::relu(tile_->forward(images));
  // Residual, so that a tile's own reading is never washed out by its neighbours'.
  for (auto& layer : context_) x = x + torch::relu(layer->forward(x));
  return {objects_->forward(x), torch::sigmoid(colours_->forward(x))};
}

ViewReaderLoss view_reader_loss(const ViewReaderOutput& out, const torch::Tensor& labels, const torch::Tensor& colours) {
  ViewReaderLoss loss;
  loss.objects = torch::nn::functional::cross_entropy(out.logits, labels);
  const torch::Tensor floor = (labels == view_reader_class(env::Object::Floor)).unsqueeze(1).to(torch::kFloat32);
  const torch::Tensor squared = (out.colours - colours).pow(2) * floor;
  loss.colour = squared.sum() / (3.0 * floor.sum()).clamp_min(1.0);
  loss.total = loss.objects + loss.colour;
  return loss;
}

ViewReader::ViewReader(const std::string& checkpoint_path) {
  ViewReaderModel model = load_checkpoint<ViewReaderModel>(checkpoint_path).model;
  model->eval();
  model_ = model.ptr();
}

ViewReader::ViewReader(std::shared_ptr<ViewReaderModelImpl> model) : model_(std::move(model)) { model_->eval(); }

ViewReader::~ViewReader() = default;
ViewReader::ViewReader(ViewReader&&) noexcept = default;
ViewReader& ViewReader::operator=(ViewReader&&) noexcept = default;

ViewReading ViewReader::read(const std::uint8_t* rgb) const {
  torch::InferenceMode guard;
  const torch::Tensor image = torch::from_blob(const_cast<std::uint8_t*>(rgb), {1, env::kViewPixels, env::kViewPixels, 3}, torch::kUInt8)
                                  .permute({0, 3, 1, 2})
                                  .to(torch::kFloat32)
                                  .div_(255.0f);
  const ViewReaderOutput out = model_->forward(image);
  const torch::Tensor probabilities = torch::softmax(out.logits[0], 0);  // [classes, j, i]
  const auto [best, index] = probabilities.max(0);
  const auto best_a = best.accessor<float, 2>();
  const auto index_a = index.accessor<int64_t, 2>();
  const torch::Tensor colours = out.colours[0].mul(255.0f).round().clamp(0, 255).to(torch::kUInt8).contiguous();
  const auto colour_a = colours.accessor<std::uint8_t, 3>();
  ViewReading reading;
  for (int i = 0; i < env::kViewTiles; ++i) {
    for (int j = 0; j < env::kViewTiles; ++j) {
      const auto k = static_cast<std::size_t>(i * env::kViewTiles + j);
      reading.objects[k] = kViewReaderObjects[static_cast<std::size_t>(index_a[j][i])];
      reading.confidence[k] = best_a[j][i];
      for (int c = 0; c < 3; ++c) reading.colours[k][static_cast<std::size_t>(c)] = colour_a[c][j][i];
    }
  }
  return reading;
}

}  // namespace haif::models
