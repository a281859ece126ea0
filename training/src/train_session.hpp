#pragma once
// The training session both models share: threads, resume-or-fresh, the optimizer and its
// restore, the run record, validation and checkpoints on the loop's schedule, RUN/final.pt.
// A model's trainer supplies only where its batches come from and what its loss is (BatchLoss).
#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>
#include <torch/torch.h>

#include "haif/core/error.hpp"
#include "haif/core/files.hpp"
#include "haif/models/checkpoint.hpp"
#include "haif/training/run_options.hpp"
#include "train_loop.hpp"

namespace haif::training {

struct StepLoss {
  torch::Tensor total;
  nlohmann::json terms = nlohmann::json::object();
};

// The model-specific half of a run.
template <typename Model>
class BatchLoss {
 public:
  virtual ~BatchLoss() = default;
  // Draws step `step`'s batch from (seed, step), so that a resumed run repeats the uninterrupted one.
  virtual StepLoss training_loss(Model& model, std::int64_t step) = 0;
  // Called before each validation pass, so that every pass scores the same batches.
  virtual void begin_validation() {}
  virtual nlohmann::json validation_terms(Model& model, int batch) = 0;
  virtual nlohmann::json describe_data() const = 0;
};

// What a trainer names and how it reads back the run a checkpoint was started with.
template <typename Model, typename TrainConfig>
struct SessionSpec {
  std::string label;     // the progress bar's, e.g. "train ego"
  std::string run_kind;  // the run record's "kind"
  std::string rate_key;  // e.g. "windows_per_s"
  // Builds the batch source for `config`; `resumed_run` is the checkpoint's run record when
  // resuming. Called before the run folder is made, so that bad data leaves nothing behind.
  std::function<std::unique_ptr<BatchLoss<Model>>(const TrainConfig& config, const nlohmann::json* resumed_run)> make_batches;
};

// checkpoint.pt carries what a resume needs; final.pt (with_optimizer false), which haif export
// ships, carries nothing of the machine (wall time, where the data lay), so the same recipe, seed
// and thread count rebuild its bytes anywhere. The card reads the time from checkpoint.pt.
inline nlohmann::json saved_record(const nlohmann::json& run, bool with_optimizer, double trained_seconds) {
  nlohmann::json record = run;
  if (with_optimizer) {
    record["trained_seconds"] = trained_seconds;
  } else if (record["data"].is_object()) {
    record["data"].erase("dir");
  }
  return record;
}

template <typename Model, typename ModelConfig, typename TrainConfig>
RunResult run_session(const SessionSpec<Model, TrainConfig>& spec, const ModelConfig& model_config_in, const TrainConfig& config_in,
                      const RunOptions& options) {
  namespace fs = std::filesystem;
  using Clock = std::chrono::steady_clock;
  if (options.threads < 1) throw UsageError("--threads must be >= 1");
  torch::set_num_threads(options.threads);
  // Views are mostly black: without flushing, gradients decay into denormal floats that run
  // several times slower on x86.
  at::globalContext().setFlushDenormal(true);
  const auto begin = Clock::now();
  const std::string checkpoint_path = options.run_dir + "/checkpoint.pt";
  const std::string metrics_path = options.run_dir + "/metrics.jsonl";
  ModelConfig model_config = model_config_in;
  TrainConfig config = config_in;
  Model model{nullptr};
  std::int64_t step = 0;
  models::Checkpoint<Model> resumed;
  RunFolderClaim claim(options.run_dir, options.resume);
  if (options.resume) {
    resumed = models::load_checkpoint<Model>(checkpoint_path);
    model = resumed.model;
    model_config = model->config();
    // The run's own config wins, so a resumed run is the run that was started; extending or
    // shortening it is the one thing a resume may change.
    config = TrainConfig::from_json(resumed.run.at("train"), "checkpoint train");
    config.steps = config_in.steps;
    config.minutes = config_in.minutes;
    step = resumed.step;
  } else {
    torch::manual_seed(config.seed);
    model = Model(model_config);
  }
  config.validate();
  const std::unique_ptr<BatchLoss<Model>> batches = spec.make_batches(config, options.resume ? &resumed.run : nullptr);
  claim.take(step);

  torch::optim::Adam optimizer(model->parameters(), torch::optim::AdamOptions(config.learning_rate).amsgrad(config.amsgrad));
  if (options.resume) models::restore_optimizer(resumed, optimizer, checkpoint_path);

  nlohmann::json run = {{"kind", spec.run_kind}, {"model", model_config.to_json()}, {"train", config.to_json()},
                        {"data", batches->describe_data()}, {"threads", options.threads}};
  double trained_seconds = options.resume && resumed.run.contains("trained_seconds") ? resumed.run["trained_seconds"].template get<double>() : 0.0;

  RunResult result;
  auto validate = [&](std::int64_t at_step) {
    torch::NoGradGuard no_grad;
    model->eval();
    batches->begin_validation();
    nlohmann::json sums = nlohmann::json::object();
    for (int b = 0; b < config.validation_batches; ++b) {
      const nlohmann::json terms = batches->validation_terms(model, b);
      for (const auto& [key, value] : terms.items()) sums[key] = sums.value(key, 0.0) + value.template get<double>() / config.validation_batches;
    }
    model->train();
    append_validation(metrics_path, sums, at_step);
    result.last_validation = sums;
  };
  auto save = [&](const std::string& path, bool with_optimizer) {
    run["validation"] = result.last_validation;
    models::save_checkpoint(path, model, with_optimizer ? &optimizer : nullptr, step, saved_record(run, with_optimizer, trained_seconds));
  };

  model->train();
  const LoopSchedule schedule = schedule_of(config, spec.label, spec.rate_key, metrics_path, options.progress);
  auto train_step = [&](std::int64_t at) {
    optimizer.zero_grad();
    const StepLoss loss = batches->training_loss(model, at);
    if (!std::isfinite(loss.total.template item<double>())) throw Error("training diverged at step " + std::to_string(at) + " (loss is not finite)");
    loss.total.backward();
    optimizer.step();
    return loss.terms;
  };
  run_training_loop(schedule, step, trained_seconds, train_step, validate, [&] { save(checkpoint_path, true); }, fs::exists(checkpoint_path),
                    fs::exists(options.run_dir + "/final.pt"));
  save(options.run_dir + "/final.pt", false);
  result.step = step;
  result.seconds = std::chrono::duration<double>(Clock::now() - begin).count();
  return result;
}

}  // namespace haif::training
