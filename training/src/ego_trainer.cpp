#include "haif/training/ego_trainer.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>

#include <torch/torch.h>

#include "haif/core/error.hpp"
#include "haif/core/files.hpp"
#include "haif/core/logging.hpp"
#include "haif/models/checkpoint.hpp"
#include "haif/training/ego_dataset.hpp"
#include "train_loop.hpp"

namespace haif::training {
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

void EgoTrainConfig::validate() const {
  const std::string w = "train";
  require_config(steps >= 1, w + ".steps", "must be >= 1");
  require_config(minutes >= 0.0, w + ".minutes", "must be >= 0");
  require_config(batch >= 1 && batch <= 4096, w + ".batch", "must be in 1..4096");
  require_config(window >= 2 && window <= 1000, w + ".window", "must be in 2..1000");
  require_config(learning_rate > 0.0 && learning_rate < 1.0, w + ".learning_rate", "must be in (0, 1)");
  require_config(kl_weight >= 0.0 && image_weight >= 0.0 && collision_weight >= 0.0, w + ".*_weight", "weights must be >= 0");
  require_config(open_loop_context >= 0 && open_loop_context < window, w + ".open_loop_context", "must be in 0..window-1");
  require_config(open_loop_weight >= 0.0, w + ".open_loop_weight", "must be >= 0");
  require_config(validation_percent >= 0 && validation_percent < 100, w + ".validation_percent", "must be in 0..99");
  require_config(validation_batches >= 1, w + ".validation_batches", "must be >= 1");
  require_config(validate_every >= 1 && checkpoint_every >= 1 && log_every >= 1, w + ".*_every", "intervals must be >= 1");
}

EgoTrainConfig EgoTrainConfig::from_json(const nlohmann::json& object, const std::string& where) {
  EgoTrainConfig c;
  ConfigReader r(object, where);
  r.read("steps", c.steps);
  r.read("minutes", c.minutes);
  r.read("batch", c.batch);
  r.read("window", c.window);
  r.read("learning_rate", c.learning_rate);
  r.read("amsgrad", c.amsgrad);
  r.read("kl_weight", c.kl_weight);
  r.read("image_weight", c.image_weight);
  r.read("collision_weight", c.collision_weight);
  r.read("open_loop_context", c.open_loop_context);
  r.read("open_loop_weight", c.open_loop_weight);
  r.read("validation_percent", c.validation_percent);
  r.read("validation_batches", c.validation_batches);
  r.read("validate_every", c.validate_every);
  r.read("checkpoint_every", c.checkpoint_every);
  r.read("log_every", c.log_every);
  r.read("seed", c.seed);
  r.finish();
  c.validate();
  return c;
}

nlohmann::json EgoTrainConfig::to_json() const {
  return {{"steps", steps}, {"minutes", minutes}, {"batch", batch}, {"window", window}, {"learning_rate", learning_rate},
          {"amsgrad", amsgrad}, {"kl_weight", kl_weight}, {"image_weight", image_weight},
          {"collision_weight", collision_weight}, {"open_loop_context", open_loop_context},
          {"open_loop_weight", open_loop_weight}, {"validation_percent", validation_percent},
          {"validation_batches", validation_batches}, {"validate_every", validate_every},
          {"checkpoint_every", checkpoint_every}, {"log_every", log_every}, {"seed", seed}};
}

void read_ego_run_config(const nlohmann::json& file, const std::string& where, models::EgoModelConfig& model, EgoTrainConfig& train) {
  ConfigReader top(file, where);
  if (top.has("model")) model = models::EgoModelConfig::from_json(file["model"], where + ".model");
  if (top.has("train")) train = EgoTrainConfig::from_json(file["train"], where + ".train");
  top.child("model");
  top.child("train");
  top.finish();
}

namespace {

struct StepLosses {
  torch::Tensor total;
  nlohmann::json terms = nlohmann::json::object();
};

StepLosses compute_losses(models::EgocentricModel& model, const EgoBatch& batch, const EgoTrainConfig& config) {
  const models::EgoLossWeights weights{config.kl_weight, config.image_weight, config.collision_weight};
  const int64_t length = batch.actions.size(1);
  const int64_t c = config.open_loop_weight > 0.0 ? config.open_loop_context : 0;
  StepLosses result;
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

}  // namespace

EgoRunResult train_ego(const models::EgoModelConfig& model_config_in, const EgoTrainConfig& config_in, const EgoRunOptions& options) {
  if (options.threads < 1) throw UsageError("--threads must be >= 1");
  torch::set_num_threads(options.threads);
  // Views are mostly black: without flushing, gradients decay into denormal floats that run
  // several times slower on x86.
  at::globalContext().setFlushDenormal(true);
  const auto begin = Clock::now();
  // The data first: a bad --data must not leave an empty run folder behind.
  SequenceDataset data = SequenceDataset::load(options.data_dir);
  if (!options.resume) ensure_directory(options.run_dir);
  const std::string checkpoint_path = options.run_dir + "/checkpoint.pt";
  const std::string metrics_path = options.run_dir + "/metrics.jsonl";

  models::EgoModelConfig model_config = model_config_in;
  EgoTrainConfig config = config_in;
  models::EgocentricModel model{nullptr};
  std::int64_t step = 0;
  models::EgoCheckpoint resumed;
  if (options.resume) {
    resumed = models::load_ego_checkpoint(checkpoint_path);
    model = resumed.model;
    model_config = model->config();
    // The run's own config wins, so a resumed run is the run that was started.
    config = EgoTrainConfig::from_json(resumed.run.at("train"), "checkpoint train");
    // Extending or shortening a run is the one thing a resume may change.
    config.steps = config_in.steps;
    config.minutes = config_in.minutes;
    step = resumed.step;
  } else {
    if (fs::exists(checkpoint_path)) throw UsageError(options.run_dir + " already holds a run; pass --resume to continue it, or choose a new --out");
    torch::manual_seed(config.seed);
    model = models::EgocentricModel(model_config);
  }
  config.validate();

  data.split(config.validation_percent);
  if (data.training().empty()) throw ConfigError("train.validation_percent leaves no training mazes");
  const std::vector<int>& validation_ids = data.validation().empty() ? data.training() : data.validation();

  torch::optim::Adam optimizer(model->parameters(), torch::optim::AdamOptions(config.learning_rate).amsgrad(config.amsgrad));
  if (options.resume) models::restore_optimizer(resumed, optimizer, checkpoint_path);

  nlohmann::json run = {{"kind", "egocentric"}, {"model", model_config.to_json()}, {"train", config.to_json()},
                        {"data", {{"dir", options.data_dir}, {"manifest_sha256", data.manifest_sha256()},
                                  {"sequences", data.sequences().size()}, {"frames", data.frames()},
                                  {"training_sequences", data.training().size()}, {"validation_sequences", data.validation().size()}}},
                        {"threads", options.threads}};
  double trained_seconds = options.resume && resumed.run.contains("trained_seconds") ? resumed.run["trained_seconds"].get<double>() : 0.0;

  EgoRunResult result;
  auto validate = [&](std::int64_t at_step) {
    torch::NoGradGuard no_grad;
    model->eval();
    Rng rng(derive_seed(config.seed ^ 0x5eed, 0));  // the same validation windows every time
    nlohmann::json sums = nlohmann::json::object();
    for (int b = 0; b < config.validation_batches; ++b) {
      torch::manual_seed(derive_seed(config.seed, 1u << 30 | static_cast<unsigned>(b)));
      const EgoBatch batch = data.sample(validation_ids, config.batch, config.window, rng);
      const StepLosses losses = compute_losses(model, batch, config);
      for (const auto& [key, value] : losses.terms.items()) sums[key] = sums.value(key, 0.0) + value.get<double>() / config.validation_batches;
    }
    model->train();
    append_validation(metrics_path, sums, at_step);
    result.last_validation = sums;
  };
  auto save = [&](const std::string& path, bool with_optimizer) {
    run["trained_seconds"] = trained_seconds;
    run["validation"] = result.last_validation;
    models::save_ego_checkpoint(path, model, with_optimizer ? &optimizer : nullptr, step, run);
  };

  model->train();
  const LoopSchedule schedule = schedule_of(config, "train ego", "windows_per_s", metrics_path, options.progress);
  auto train_step = [&](std::int64_t at) {
    // Every step's randomness comes from (seed, step), so a resumed run draws what the
    // uninterrupted run would have drawn.
    Rng rng(derive_seed(config.seed, static_cast<std::uint64_t>(at)));
    torch::manual_seed(derive_seed(config.seed ^ 0x70c4, static_cast<std::uint64_t>(at)));
    const EgoBatch batch = data.sample(data.training(), config.batch, config.window, rng);
    optimizer.zero_grad();
    const StepLosses losses = compute_losses(model, batch, config);
    if (!std::isfinite(losses.terms["loss"].get<double>())) throw Error("training diverged at step " + std::to_string(at) + " (loss is not finite)");
    losses.total.backward();
    optimizer.step();
    return losses.terms;
  };
  run_training_loop(schedule, step, trained_seconds, train_step, validate, [&] { save(checkpoint_path, true); }, fs::exists(checkpoint_path));
  save(options.run_dir + "/final.pt", false);
  result.step = step;
  result.seconds = std::chrono::duration<double>(Clock::now() - begin).count();
  return result;
}

}  // namespace haif::training
