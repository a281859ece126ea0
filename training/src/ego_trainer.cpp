#include "haif/training/ego_trainer.hpp"

#include <memory>

#include <torch/torch.h>

#include "haif/core/config.hpp"
#include "haif/core/error.hpp"
#include "haif/core/knobs.hpp"
#include "haif/training/ego_dataset.hpp"
#include "train_session.hpp"

namespace haif::training {
namespace {

// The field table of the egocentric trainer's own keys (section "train", beside the session's).
template <class Config, class Visit>
void for_each_ego_knob(Config& c, Visit&& visit) {
  visit("window", c.window, knobs::closed(2, 1000, "must be in 2..1000"));
  visit("kl_weight", c.kl_weight, knobs::at_least(0, "must be >= 0"));
  visit("image_weight", c.image_weight, knobs::at_least(0, "must be >= 0"));
  visit("collision_weight", c.collision_weight, knobs::at_least(0, "must be >= 0"));
  visit("open_loop_context", c.open_loop_context, knobs::at_least(0, "must be in 0..window-1"));  // and < window, below
  visit("open_loop_weight", c.open_loop_weight, knobs::at_least(0, "must be >= 0"));
  visit("validation_percent", c.validation_percent, knobs::closed(0, 99, "must be in 0..99"));
}

}  // namespace

void EgoTrainConfig::validate() const {
  validate_session();
  for_each_ego_knob(*this, knobs::Checker{"train."});
  require_config(open_loop_context < window, "train.open_loop_context", "must be in 0..window-1, got " + std::to_string(open_loop_context));
}

EgoTrainConfig EgoTrainConfig::from_json(const nlohmann::json& object, const std::string& where) {
  EgoTrainConfig c;
  ConfigReader r(object, where);
  c.read_session(r);
  knobs::Reader read(r);
  for_each_ego_knob(c, read);
  read.finish();
  c.validate();
  return c;
}

nlohmann::json EgoTrainConfig::to_json() const {
  nlohmann::json out = nlohmann::json::object();
  for_each_ego_knob(*this, knobs::Writer{out});
  write_session(out);
  return out;
}

void read_ego_run_config(const nlohmann::json& file, const std::string& where, models::EgoModelConfig& model, EgoTrainConfig& train) {
  ConfigReader top(file, where);
  top.section("model", model);
  top.section("train", train);
  top.finish();
}

namespace {

StepLoss compute_losses(models::EgocentricModel& model, const EgoBatch& batch, const EgoTrainConfig& config) {
  const models::EgoLossWeights weights{config.kl_weight, config.image_weight, config.collision_weight};
  const int64_t length = batch.actions.size(1);
  const int64_t c = config.open_loop_weight > 0.0 ? config.open_loop_context : 0;
  StepLoss result;
  auto add_terms = [&](const models::EgoLoss& loss, double share) {
    result.total = result.total.defined() ? result.total + share * loss.total : share * loss.total;
    for (const auto& [key, term] : {std::pair{"kl", loss.kl}, std::pair{"image", loss.image}, std::pair{"collision", loss.collision}}) {
      result.terms[key] = result.terms.value(key, 0.0) + share * term.item<double>();
    }
  };
  if (c == 0) {
    const models::EgoSequenceOutput out = model->observe(batch.actions, batch.images);
    add_terms(models::ego_loss(model, out, batch.images, batch.collisions, weights), 1.0);
  } else {
    // Filtering the window in two pieces is the same computation as in one; the split point is
    // where the open-loop prediction starts from.
    auto piece = [&](int64_t from, int64_t count) {
      return EgoBatch{batch.actions.narrow(1, from, count), batch.images.narrow(1, from, count), batch.collisions.narrow(1, from, count)};
    };
    const EgoBatch head = piece(0, c), tail = piece(c, length - c);
    const models::EgoSequenceOutput context = model->observe(head.actions, head.images);
    const models::EgoSequenceOutput rest = model->observe(tail.actions, tail.images, &context.final_state);
    add_terms(models::ego_loss(model, context, head.images, head.collisions, weights), static_cast<double>(c) / length);
    add_terms(models::ego_loss(model, rest, tail.images, tail.collisions, weights), static_cast<double>(length - c) / length);
    const auto rollout = model->imagine(context.final_state, tail.actions, /*use_mean=*/false);
    const torch::Tensor image = models::image_error(rollout.images, tail.images);
    const torch::Tensor collision = models::collision_error(*model, rollout.collision_logits, tail.collisions);
    result.total = result.total + config.open_loop_weight * (config.image_weight * image + config.collision_weight * collision);
    result.terms["open_loop_image"] = image.item<double>();
    result.terms["open_loop_collision"] = collision.item<double>();
  }
  result.terms["loss"] = result.total.item<double>();
  return result;
}

// Windows of a collected dataset, split by maze.
class EgoBatches final : public BatchLoss<models::EgocentricModel> {
 public:
  EgoBatches(const EgoTrainConfig& config, const std::string& data_dir) : config_(config), data_(SequenceDataset::load(data_dir)), data_dir_(data_dir) {
    data_.split(config.validation_percent);
    if (data_.training().empty()) throw ConfigError("train.validation_percent leaves no training mazes");
  }

  StepLoss training_loss(models::EgocentricModel& model, std::int64_t step) override {
    Rng rng(derive_seed(config_.seed, static_cast<std::uint64_t>(step)));
    torch::manual_seed(derive_seed(config_.seed ^ 0x70c4, static_cast<std::uint64_t>(step)));
    const EgoBatch batch = data_.sample(data_.training(), config_.batch, config_.window, rng);
    return compute_losses(model, batch, config_);
  }

  void begin_validation() override { validation_rng_ = Rng(derive_seed(config_.seed ^ 0x5eed, 0)); }

  nlohmann::json validation_terms(models::EgocentricModel& model, int b) override {
    const std::vector<int>& ids = data_.validation().empty() ? data_.training() : data_.validation();
    torch::manual_seed(derive_seed(config_.seed, 1u << 30 | static_cast<unsigned>(b)));
    const EgoBatch batch = data_.sample(ids, config_.batch, config_.window, validation_rng_);
    return compute_losses(model, batch, config_).terms;
  }

  nlohmann::json describe_data() const override {
    return {{"dir", data_dir_}, {"manifest_sha256", data_.manifest_sha256()}, {"sequences", data_.sequences().size()},
            {"frames", data_.frames()}, {"training_sequences", data_.training().size()}, {"validation_sequences", data_.validation().size()}};
  }

 private:
  EgoTrainConfig config_;
  SequenceDataset data_;
  std::string data_dir_;
  Rng validation_rng_{0};
};

}  // namespace

RunResult train_ego(const models::EgoModelConfig& model_config, const EgoTrainConfig& config, const RunOptions& options) {
  SessionSpec<models::EgocentricModel, EgoTrainConfig> spec;
  spec.label = "train ego";
  spec.run_kind = "egocentric";
  spec.rate_key = "windows_per_s";
  spec.make_batches = [&](const EgoTrainConfig& c, const nlohmann::json*) { return std::make_unique<EgoBatches>(c, options.data_dir); };
  return run_session(spec, model_config, config, options);
}

RunResult train_ego(const TrainRequest& request) {
  models::EgoModelConfig model;
  EgoTrainConfig train;
  if (!request.config_path.empty()) read_ego_run_config(load_json_file(request.config_path), request.config_path, model, train);
  train.apply_budget(request);
  train.validate();
  return train_ego(model, train, request.run);
}

}  // namespace haif::training
