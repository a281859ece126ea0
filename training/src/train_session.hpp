#pragma once
// The training session both world models share, on the trainers' skeleton (training_session.hpp):
// the optimizer and its restore, the run record, validation over batches. A model's trainer
// supplies only where its batches come from and what its loss is (BatchLoss).
#include <cmath>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>
#include <torch/torch.h>

#include "haif/core/error.hpp"
#include "haif/models/checkpoint.hpp"
#include "haif/training/run_options.hpp"
#include "train_loop.hpp"
#include "training_session.hpp"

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

// One world model's run: Adam on the BatchLoss's steps, validation averaged over its batches.
template <typename Model, typename ModelConfig, typename TrainConfig>
class ModelSession final : public TrainingSession {
 public:
  ModelSession(const SessionSpec<Model, TrainConfig>& spec, const ModelConfig& model_config_in, const TrainConfig& config_in,
               const RunOptions& options, const SessionPaths& paths)
      : label_(spec.label), rate_key_(spec.rate_key), metrics_path_(paths.metrics), model_config_(model_config_in), config_(config_in) {
    models::Checkpoint<Model> resumed;
    if (options.resume) {
      resumed = models::load_checkpoint<Model>(paths.checkpoint);
      model_ = resumed.model;
      model_config_ = model_->config();
      // The run's own config wins, so a resumed run is the run that was started; extending or
      // shortening it is the one thing a resume may change.
      config_ = TrainConfig::from_json(resumed.run.at("train"), "checkpoint train");
      config_.steps = config_in.steps;
      config_.minutes = config_in.minutes;
      step = resumed.step;
    } else {
      torch::manual_seed(config_.seed);
      model_ = Model(model_config_);
    }
    config_.validate();
    batches_ = spec.make_batches(config_, options.resume ? &resumed.run : nullptr);
    optimizer_ = std::make_unique<torch::optim::Adam>(model_->parameters(),
                                                      torch::optim::AdamOptions(config_.learning_rate).amsgrad(config_.amsgrad));
    if (options.resume) models::restore_optimizer(resumed, *optimizer_, paths.checkpoint);
    run_ = {{"kind", spec.run_kind}, {"model", model_config_.to_json()}, {"train", config_.to_json()},
            {"data", batches_->describe_data()}, {"threads", options.threads}};
    trained_seconds = options.resume && resumed.run.contains("trained_seconds") ? resumed.run["trained_seconds"].template get<double>() : 0.0;
    model_->train();
  }

  LoopSchedule schedule() const override { return schedule_of(config_, label_, rate_key_, metrics_path_, true); }

  nlohmann::json train_step(std::int64_t at) override {
    optimizer_->zero_grad();
    const StepLoss loss = batches_->training_loss(model_, at);
    if (!std::isfinite(loss.total.template item<double>())) throw Error("training diverged at step " + std::to_string(at) + " (loss is not finite)");
    loss.total.backward();
    optimizer_->step();
    return loss.terms;
  }

  void validate(std::int64_t at) override {
    torch::NoGradGuard no_grad;
    model_->eval();
    batches_->begin_validation();
    nlohmann::json sums = nlohmann::json::object();
    for (int b = 0; b < config_.validation_batches; ++b) {
      const nlohmann::json terms = batches_->validation_terms(model_, b);
      for (const auto& [key, value] : terms.items()) sums[key] = sums.value(key, 0.0) + value.template get<double>() / config_.validation_batches;
    }
    model_->train();
    append_validation(metrics_path_, sums, at);
    last_validation = sums;
  }

  void save(const std::string& path, bool with_optimizer) override {
    run_["validation"] = last_validation;
    models::save_checkpoint(path, model_, with_optimizer ? optimizer_.get() : nullptr, step, saved_record(run_, with_optimizer, trained_seconds));
  }

 private:
  std::string label_, rate_key_, metrics_path_;
  ModelConfig model_config_;
  TrainConfig config_;
  Model model_{nullptr};
  std::unique_ptr<BatchLoss<Model>> batches_;
  std::unique_ptr<torch::optim::Adam> optimizer_;
  nlohmann::json run_;
};

template <typename Model, typename ModelConfig, typename TrainConfig>
RunResult run_session(const SessionSpec<Model, TrainConfig>& spec, const ModelConfig& model_config, const TrainConfig& config,
                      const RunOptions& options) {
  return run_training_session(options, [&](const SessionPaths& paths) -> std::unique_ptr<TrainingSession> {
    return std::make_unique<ModelSession<Model, ModelConfig, TrainConfig>>(spec, model_config, config, options, paths);
  });
}

}  // namespace haif::training
