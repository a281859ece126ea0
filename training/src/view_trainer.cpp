#include "haif/training/view_trainer.hpp"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <memory>

#include <torch/torch.h>

#include "haif/core/config.hpp"
#include "haif/core/error.hpp"
#include "haif/core/knobs.hpp"
#include "haif/core/rng.hpp"
#include "haif/env/environment.hpp"
#include "haif/env/maze.hpp"
#include "haif/env/maze_config.hpp"
#include "haif/models/view_reader_model.hpp"
#include "haif/perturb/perturb_spec.hpp"
#include "haif/perturb/view_perturber.hpp"
#include "train_session.hpp"

namespace haif::training {
namespace {

template <class Config, class Visit>
void for_each_view_knob(Config& c, Visit&& visit) {
  visit("layouts", c.layouts, knobs::anything());  // each "RxC", below
  visit("room_widths", c.room_widths, knobs::list_of(0, 3, 12, "room widths must be in 3..12"));
  visit("perturb", c.perturb, knobs::anything());  // each a spec text, below
  visit("first_maze_seed", c.first_maze_seed, knobs::anything());  // below the held-out seeds with all mazes: below
  visit("mazes", c.mazes, knobs::at_least(1, "must be >= 1"));
  visit("validation_mazes", c.validation_mazes, knobs::at_least(1, "must be >= 1"));
  visit("views_per_walk", c.views_per_walk, knobs::closed(1, 64, "must be in 1..64"));
  visit("steps_between_views", c.steps_between_views, knobs::closed(1, 50, "must be in 1..50"));
  visit("max_burn_in", c.max_burn_in, knobs::closed(0, 1000, "must be in 0..1000"));
  visit("forward_probability", c.forward_probability, knobs::closed(0, 1, "must be in 0..1"));
}

struct Layout {
  int rows = 0, cols = 0;
};

Layout parse_layout(const std::string& text) {
  Layout l;
  try {
    env::parse_room_layout(text, l.rows, l.cols);
  } catch (const UsageError& e) {
    knobs::reject("train.layouts", e.what());
  }
  if (l.rows < 1 || l.rows > 10 || l.cols < 1 || l.cols > 10) knobs::reject("train.layouts", "rooms per side must be in 1..10, got \"" + text + "\"");
  return l;
}

// Every room colour the environment can draw (repaint uses the other ones), so that the reader
// never meets a floor it was not shown.
const std::vector<env::Colour> kRoomColours = {env::Colour::Red, env::Colour::Green, env::Colour::Blue,
                                               env::Colour::Purple, env::Colour::Yellow, env::Colour::Grey};

env::Action random_action(Rng& rng, double forward_probability) {
  if (rng.bernoulli(forward_probability)) return env::Action::Forward;
  return rng.bernoulli(0.5) ? env::Action::TurnLeft : env::Action::TurnRight;
}

// One view's labels: the symbolic view's objects (the agent's cell Empty), or all unseen when the
// frame was dropped; the clean tile's centre pixel as its floor colour.
void label_view(const env::Observation& clean, bool dropped, std::int64_t* labels, float* colours) {
  const int unseen = models::view_reader_class(env::Object::Unseen);
  for (int i = 0; i < env::kViewTiles; ++i) {
    for (int j = 0; j < env::kViewTiles; ++j) {
      int label = models::view_reader_class(static_cast<env::Object>(clean.symbolic_cell(i, j)[0]));
      if (label < 0) label = unseen;  // no such object in these mazes
      if (i == 3 && j == env::kViewTiles - 1) label = models::view_reader_class(env::Object::Empty);
      else if (dropped) label = unseen;
      labels[j * env::kViewTiles + i] = label;
      const std::uint8_t* p = clean.rgb.data() + ((j * env::kTilePixels + env::kTilePixels / 2) * env::kViewPixels + i * env::kTilePixels + env::kTilePixels / 2) * 3;
      for (int c = 0; c < 3; ++c) colours[(c * env::kViewTiles + j) * env::kViewTiles + i] = static_cast<float>(p[c]) / 255.0f;
    }
  }
}

}  // namespace

void ViewTrainConfig::validate() const {
  validate_session();
  for_each_view_knob(*this, knobs::Checker{"train."});
  require_config(!layouts.empty(), "train.layouts", "needs at least one layout");
  for (const std::string& layout : layouts) parse_layout(layout);
  require_config(!room_widths.empty(), "train.room_widths", "needs at least one width");
  require_config(!perturb.empty(), "train.perturb", "needs at least one level (\"none\" for exact views)");
  for (const std::string& text : perturb) {
    if (text != "none") perturb::parse_perturb_spec(text, "train.perturb");
  }
  const std::uint64_t last = first_maze_seed + static_cast<std::uint64_t>(mazes) + static_cast<std::uint64_t>(validation_mazes);
  require_config(last <= 100000, "train.first_maze_seed", "training and validation mazes must stay below the held-out seeds (100000)");
}

ViewTrainConfig ViewTrainConfig::from_json(const nlohmann::json& object, const std::string& where) {
  ViewTrainConfig c;
  ConfigReader r(object, where);
  c.read_session(r);
  knobs::Reader read(r);
  for_each_view_knob(c, read);
  read.finish();
  c.validate();
  return c;
}

nlohmann::json ViewTrainConfig::to_json() const {
  nlohmann::json out = nlohmann::json::object();
  for_each_view_knob(*this, knobs::Writer{out});
  write_session(out);
  return out;
}

void read_view_run_config(const nlohmann::json& file, const std::string& where, models::ViewReaderConfig& model, ViewTrainConfig& train) {
  ConfigReader top(file, where);
  top.section("model", model);
  top.section("train", train);
  top.finish();
}

ViewBatch draw_view_batch(const ViewTrainConfig& config, std::uint64_t seed, std::uint64_t first_seed, int mazes, int walks, int level) {
  std::vector<Layout> layouts;
  for (const std::string& text : config.layouts) layouts.push_back(parse_layout(text));
  std::vector<perturb::PerturbSpec> specs;
  for (const std::string& text : config.perturb) specs.push_back(text == "none" ? perturb::PerturbSpec{} : perturb::parse_perturb_spec(text, "train.perturb"));
  Rng rng(seed);
  const int views = walks * config.views_per_walk;
  ViewBatch batch;
  batch.images.resize(static_cast<std::size_t>(views) * env::kViewBytes);
  batch.labels.resize(static_cast<std::size_t>(views) * 49);
  batch.colours.resize(static_cast<std::size_t>(views) * 3 * 49);
  batch.level.reserve(static_cast<std::size_t>(views));
  for (int w = 0; w < walks; ++w) {
    env::MazeConfig maze;
    const Layout& layout = layouts[static_cast<std::size_t>(rng.uniform_int(0, static_cast<std::int64_t>(layouts.size()) - 1))];
    maze.rooms_rows = layout.rows;
    maze.rooms_cols = layout.cols;
    maze.room_tiles = config.room_widths[static_cast<std::size_t>(rng.uniform_int(0, static_cast<std::int64_t>(config.room_widths.size()) - 1))];
    maze.room_colours = kRoomColours;
    const std::uint64_t maze_seed = first_seed + static_cast<std::uint64_t>(rng.uniform_int(0, mazes - 1));
    const int walk_level = level >= 0 ? level : static_cast<int>(rng.uniform_int(0, static_cast<std::int64_t>(specs.size()) - 1));
    const perturb::ViewPerturber perturber(specs[static_cast<std::size_t>(walk_level)].view, rng.next_u64());
    env::Environment environment(env::generate_maze(maze, maze_seed));
    environment.reset();
    std::uint64_t frame = 0;
    auto walk = [&](std::int64_t steps) {
      for (std::int64_t s = 0; s < steps; ++s, ++frame) environment.step(random_action(rng, config.forward_probability));
    };
    walk(rng.uniform_int(0, config.max_burn_in));
    for (int v = 0; v < config.views_per_walk; ++v) {
      const std::size_t k = static_cast<std::size_t>(w * config.views_per_walk + v);
      const env::Observation& clean = environment.observation();
      std::uint8_t* image = batch.images.data() + k * env::kViewBytes;
      std::memcpy(image, clean.rgb.data(), env::kViewBytes);
      perturber.apply(frame, image);
      label_view(clean, perturber.active() && perturber.dropped(frame), batch.labels.data() + k * 49, batch.colours.data() + k * 147);
      batch.level.push_back(walk_level);
      walk(config.steps_between_views);
    }
  }
  return batch;
}

namespace {

struct BatchTensors {
  torch::Tensor images, labels, colours;
};

BatchTensors to_tensors(ViewBatch& batch) {
  const auto n = static_cast<int64_t>(batch.size());
  return {torch::from_blob(batch.images.data(), {n, env::kViewPixels, env::kViewPixels, 3}, torch::kUInt8).permute({0, 3, 1, 2}).to(torch::kFloat32).div_(255.0f),
          torch::from_blob(batch.labels.data(), {n, env::kViewTiles, env::kViewTiles}, torch::kInt64).clone(),
          torch::from_blob(batch.colours.data(), {n, 3, env::kViewTiles, env::kViewTiles}, torch::kFloat32).clone()};
}

class ViewBatches final : public BatchLoss<models::ViewReaderModel> {
 public:
  explicit ViewBatches(const ViewTrainConfig& config) : config_(config) {}

  StepLoss training_loss(models::ViewReaderModel& model, std::int64_t step) override {
    const int walks = std::max(1, config_.batch / config_.views_per_walk);
    ViewBatch batch = draw_view_batch(config_, derive_seed(config_.seed, static_cast<std::uint64_t>(step)), config_.first_maze_seed, config_.mazes, walks);
    const BatchTensors t = to_tensors(batch);
    const models::ViewReaderLoss loss = models::view_reader_loss(model->forward(t.images), t.labels, t.colours);
    StepLoss out;
    out.total = loss.total;
    out.terms = {{"loss", loss.total.item<double>()}, {"objects", loss.objects.item<double>()}, {"colour", loss.colour.item<double>()}};
    return out;
  }

  // Every validation batch scores each level on the same number of walks of the validation mazes.
  nlohmann::json validation_terms(models::ViewReaderModel& model, int b) override {
    nlohmann::json terms = nlohmann::json::object();
    const int walks = std::max(1, config_.batch / config_.views_per_walk / static_cast<int>(config_.perturb.size()));
    double loss = 0.0;
    for (std::size_t level = 0; level < config_.perturb.size(); ++level) {
      ViewBatch batch = draw_view_batch(config_, derive_seed(config_.seed ^ 0x5eed, static_cast<std::uint64_t>(b) * 64 + level),
                                        config_.first_maze_seed + static_cast<std::uint64_t>(config_.mazes), config_.validation_mazes, walks,
                                        static_cast<int>(level));
      const BatchTensors t = to_tensors(batch);
      const models::ViewReaderOutput out = model->forward(t.images);
      loss += models::view_reader_loss(out, t.labels, t.colours).total.item<double>() / static_cast<double>(config_.perturb.size());
      const torch::Tensor right = out.logits.argmax(1) == t.labels;
      terms["accuracy_" + view_level_key(config_.perturb[level])] = right.to(torch::kFloat64).mean().item<double>();
    }
    terms["loss"] = loss;
    return terms;
  }

  nlohmann::json describe_data() const override {
    return {{"generated", true}, {"first_maze_seed", config_.first_maze_seed}, {"mazes", config_.mazes}, {"validation_mazes", config_.validation_mazes}};
  }

 private:
  ViewTrainConfig config_;
};

}  // namespace

std::string view_level_key(const std::string& perturb) {
  std::string key;
  for (const char c : perturb) key += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return key;
}

RunResult train_view(const models::ViewReaderConfig& model_config, const ViewTrainConfig& config, const RunOptions& options) {
  SessionSpec<models::ViewReaderModel, ViewTrainConfig> spec;
  spec.label = "train view";
  spec.run_kind = "view_reader";
  spec.rate_key = "views_per_s";
  spec.make_batches = [](const ViewTrainConfig& c, const nlohmann::json*) { return std::make_unique<ViewBatches>(c); };
  return run_session(spec, model_config, config, options);
}

RunResult train_view(const TrainRequest& request) {
  models::ViewReaderConfig model;
  ViewTrainConfig train;
  if (!request.config_path.empty()) read_view_run_config(load_json_file(request.config_path), request.config_path, model, train);
  train.apply_budget(request);
  train.validate();
  return train_view(model, train, request.run);
}

}  // namespace haif::training
