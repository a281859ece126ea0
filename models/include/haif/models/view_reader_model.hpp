#pragma once
// The view reader's network (LibTorch; the agent reads it through view_reader.hpp).
#include <array>

#include <torch/torch.h>

#include "haif/env/types.hpp"
#include "haif/models/view_reader_config.hpp"

namespace haif::models {

// The objects a view of these mazes shows, in the order of the class logits: what the view's
// cells hold (the agent's own cell reads as Empty, a cell the view does not show as Unseen).
inline constexpr std::array<env::Object, 6> kViewReaderObjects = {env::Object::Unseen, env::Object::Empty, env::Object::Wall,
                                                                   env::Object::Floor, env::Object::Door, env::Object::Goal};
// The class of `object`, or -1 for an object these mazes do not hold.
int view_reader_class(env::Object object);

struct ViewReaderOutput {
  torch::Tensor logits;   // [N, classes, 7 (view row j), 7 (view column i)]
  torch::Tensor colours;  // [N, 3, 7, 7] in [0, 1]: the floor colour of an exact render
};

class ViewReaderModelImpl : public torch::nn::Module {
 public:
  explicit ViewReaderModelImpl(const ViewReaderConfig& config);
  const ViewReaderConfig& config() const { return config_; }
  // images [N, 3, 56, 56] in [0, 1].
  ViewReaderOutput forward(const torch::Tensor& images);

 private:
  ViewReaderConfig config_;
  torch::nn::Conv2d tile_{nullptr};
  std::vector<torch::nn::Conv2d> context_;
  torch::nn::Conv2d objects_{nullptr}, colours_{nullptr};
};
TORCH_MODULE(ViewReaderModel);

// The reader's loss on a batch: cross-entropy of every cell's class, plus the squared error of
// the floor colour on cells whose label is Floor. labels [N, 7, 7] long (view row, column);
// colours [N, 3, 7, 7] in [0, 1].
struct ViewReaderLoss {
  torch::Tensor total;
  torch::Tensor objects;
  torch::Tensor colour;
};
ViewReaderLoss view_reader_loss(const ViewReaderOutput& out, const torch::Tensor& labels, const torch::Tensor& colours);

}  // namespace haif::models
