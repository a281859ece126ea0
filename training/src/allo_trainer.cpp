#include "haif/training/allo_trainer.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>

#include <torch/torch.h>

#include "haif/core/error.hpp"
#include "haif/core/files.hpp"
#include "haif/models/allo_checkpoint.hpp"
#include "haif/training/allo_loss.hpp"
#include "haif/training/ego_dataset.hpp"
#include "train_loop.hpp"

namespace haif::training {
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

void AlloTrainConfig::validate() const {
  const std::string w = "train";
  require_config(steps >= 1, w + ".steps", "must be >= 1");
  require_config(minutes >= 0.0, w + ".minutes", "must be >= 0");
  require_config(batch >= 1 && batch <= 4096, w + ".batch", "must be in 1..4096");
  require_config(views >= 2 && views <= 1000, w + ".views", "must be in 2..1000");
  require_config(min_query >= 1 && max_query >= min_query && max_query <= views, w + ".min_query",
                 "need 1 <= min_query <= max_query <= views");
  require_config(min_context >= 1 && min_context <= views - min_query, w + ".min_context", "must be in 1..views - min_query");
  require_config(context_distribution == "uniform" || context_distribution == "log_uniform", w + ".context_distribution",
                 "must be \"uniform\" or \"log_uniform\", got \"" + context_distribution + "\"");
  require_config(learning_rate > 0.0 && learning_rate < 1.0, w + ".learning_rate", "must be in (0, 1)");
  require_config(kl_weight >= 0.0, w + ".kl_weight", "must be >= 0");
  require_config(validation_batches >= 1, w + ".validation_batches", "must be >= 1");
  require_config(validate_every >= 1 && checkpoint_every >= 1 && log_every >= 1, w + ".*_every", "intervals must be >= 1");
}

AlloTrainConfig AlloTrainConfig::from_json(const nlohmann::json& object, const std::string& where) {
  AlloTrainConfig c;
  ConfigReader r(object, where);
  r.read("steps", c.steps);
  r.read("minutes", c.minutes);
  r.read("batch", c.batch);
  r.read("views", c.views);
  r.read("min_context", c.min_context);
  r.read("context_distribution", c.context_distribution);
  r.read("min_query", c.min_query);
  r.read("max_query", c.max_query);
  r.read("learning_rate", c.learning_rate);
  r.read("amsgrad", c.amsgrad);
  r.read("kl_weight", c.kl_weight);
  r.read("validation_batches", c.validation_batches);
  r.read("validate_every", c.validate_every);
  r.read("checkpoint_every", c.checkpoint_every);
  r.read("log_every", c.log_every);
  r.read("seed", c.seed);
  r.finish();
  c.validate();
  return c;
}

nlohmann::json AlloTrainConfig::to_json() const {
  return {{"steps", steps}, {"minutes", minutes}, {"batch", batch}, {"views", views}, {"min_context", min_context}, {"context_distribution", context_distribution},
          {"min_query", min_query}, {"max_query", max_query}, {"learning_rate", learning_rate}, {"amsgrad", amsgrad},
          {"kl_weight", kl_weight}, {"validation_batches", validation_batches}, {"validate_every", validate_every},
          {"checkpoint_every", checkpoint_every}, {"log_every", log_every}, {"seed", seed}};
}

void read_allo_run_config(const nlohmann::json& file, const std::string& where, models::AlloModelConfig& model,
                          AlloTrainConfig& train, PlaceStreamConfig& places) {
  ConfigReader top(file, where);
  if (top.has("model")) model = models::AlloModelConfig::from_json(file["model"], where + ".model");
  if (top.has("train")) train = AlloTrainConfig::from_json(file["train"], where + ".train");
  if (top.has("places")) places = PlaceStreamConfig::from_json(file["places"], where + ".places");
  top.child("model");
  top.child("train");
  top.child("places");
  top.finish();
}

namespace {

// Where batches come from: the generator, or windows of a collected dataset split by maze.
class PlaceSource {
 public:
  PlaceSource(const PlaceStreamConfig& places, const AlloTrainConfig& train, const std::string& data_dir)
      : views_(train.views), training_stream_(places, train.views, false), validation_stream_(places, train.views, true) {
    if (data_dir.empty()) return;
    dataset_ = std::make_unique<SequenceDataset>(SequenceDataset::load(data_dir));
    for (const auto& s : dataset_->sequences()) {
      if (s.frames() < views_) {
        throw FormatError(data_dir + ": sequences of " + std::to_string(s.frames()) + " frames are shorter than train.views = " +
                          std::to_string(views_));
      }
    }
    dataset_->split(10);
    if (dataset_->training().empty()) throw ConfigError(data_dir + ": too few mazes to hold some out for validation");
  }

  PlaceBatch batch(bool validation, std::uint64_t seed, std::uint64_t first_index, int rows) const {
    if (!dataset_) return (validation ? validation_stream_ : training_stream_).batch(seed, first_index, rows);
    const std::vector<int>& ids = validation && !dataset_->validation().empty() ? dataset_->validation() : dataset_->training();
    Rng rng(derive_seed(seed, first_index));
    std::vector<const Sequence*> chosen;
    std::vector<int> starts;
    for (int r = 0; r < rows; ++r) {
      const Sequence& s = dataset_->sequences()[static_cast<std::size_t>(ids[static_cast<std::size_t>(rng.uniform_int(0, static_cast<std::int64_t>(ids.size()) - 1))])];
      chosen.push_back(&s);
      starts.push_back(static_cast<int>(rng.uniform_int(0, s.frames() - views_)));
    }
    return make_place_batch(chosen, starts, views_);
  }

  nlohmann::json describe(const std::string& data_dir, const PlaceStreamConfig& places) const {
    if (!dataset_) return {{"source", "generated"}, {"places", places.to_json()}};
    return {{"source", "dataset"}, {"dir", data_dir}, {"manifest_sha256", dataset_->manifest_sha256()},
            {"sequences", dataset_->sequences().size()}, {"frames", dataset_->frames()}};
  }

 private:
  int views_;
  PlaceStream training_stream_, validation_stream_;
  std::unique_ptr<SequenceDataset> dataset_;
};

}  // namespace

AlloRunResult train_allo(const models::AlloModelConfig& model_config_in, const AlloTrainConfig& config_in,
                         const PlaceStreamConfig& places_in, const AlloRunOptions& options) {
  if (options.threads < 1) throw UsageError("--threads must be >= 1");
  torch::set_num_threads(options.threads);
  at::globalContext().setFlushDenormal(true);
  const auto begin = Clock::now();
  const std::string checkpoint_path = options.run_dir + "/checkpoint.pt";
  const std::string metrics_path = options.run_dir + "/metrics.jsonl";

  models::AlloModelConfig model_config = model_config_in;
  AlloTrainConfig config = config_in;
  PlaceStreamConfig places = places_in;
  models::AllocentricModel model{nullptr};
  std::int64_t step = 0;
  models::AlloCheckpoint resumed;
  if (options.resume) {
    resumed = models::load_allo_checkpoint(checkpoint_path);
    model = resumed.model;
    model_config = model->config();
    config = AlloTrainConfig::from_json(resumed.run.at("train"), "checkpoint train");
    // A run continues on the data it started with.
    const nlohmann::json& data = resumed.run.at("data");
    if (data.value("source", "") == "generated") {
      if (!options.data_dir.empty()) throw UsageError(options.run_dir + " trained on generated place sequences; resume it without --data");
      places = PlaceStreamConfig::from_json(data["places"], "checkpoint places");
    } else if (options.data_dir != data.value("dir", "")) {
      throw UsageError(options.run_dir + " trained on " + data.value("dir", "?") + "; resume it with --data " + data.value("dir", "?"));
    }
    config.steps = config_in.steps;
    config.minutes = config_in.minutes;
    step = resumed.step;
  } else {
    if (fs::exists(checkpoint_path)) throw UsageError(options.run_dir + " already holds a run; pass --resume to continue it, or choose a new --out");
    torch::manual_seed(config.seed);
    model = models::AllocentricModel(model_config);
  }
  config.validate();
  places.validate();
  // The data before the run folder: a bad --data must not leave an empty run behind.
  const PlaceSource source(places, config, options.data_dir);
  if (!options.resume) ensure_directory(options.run_dir);

  torch::optim::Adam optimizer(model->parameters(), torch::optim::AdamOptions(config.learning_rate).amsgrad(config.amsgrad));
  if (options.resume) models::restore_optimizer(resumed, optimizer, checkpoint_path);

  nlohmann::json run = {{"kind", "allocentric"}, {"model", model_config.to_json()}, {"train", config.to_json()},
                        {"data", source.describe(options.data_dir, places)}, {"threads", options.threads}};
  double trained_seconds = options.resume && resumed.run.contains("trained_seconds") ? resumed.run["trained_seconds"].get<double>() : 0.0;

  AlloRunResult result;
  auto validate = [&](std::int64_t at_step) {
    torch::NoGradGuard no_grad;
    model->eval();
    nlohmann::json sums = nlohmann::json::object();
    for (int b = 0; b < config.validation_batches; ++b) {
      // The same validation batches and splits every time; the belief mean, as at run time.
      const std::uint64_t stream = 1u << 30 | static_cast<unsigned>(b);
      const PlaceBatch batch = source.batch(true, config.seed ^ 0x5eed, static_cast<std::uint64_t>(b) * config.batch, config.batch);
      Rng rng(derive_seed(config.seed, stream));
      const AlloLoss loss = allo_loss(model, batch, draw_split(config, rng), config.kl_weight, /*sample=*/false);
      for (const auto& [key, value] : loss.terms.items()) sums[key] = sums.value(key, 0.0) + value.get<double>() / config.validation_batches;
    }
    model->train();
    append_validation(metrics_path, sums, at_step);
    result.last_validation = sums;
  };
  auto save = [&](const std::string& path, bool with_optimizer) {
    run["trained_seconds"] = trained_seconds;
    run["validation"] = result.last_validation;
    models::save_allo_checkpoint(path, model, with_optimizer ? &optimizer : nullptr, step, run);
  };

  model->train();
  const LoopSchedule schedule = schedule_of(config, "train allo", "sequences_per_s", metrics_path, options.progress);
  auto train_step = [&](std::int64_t at) {
    // Every draw of a step comes from (seed, step): a resumed run repeats the uninterrupted one.
    const auto s = static_cast<std::uint64_t>(at);
    const PlaceBatch batch = source.batch(false, config.seed, s * static_cast<std::uint64_t>(config.batch), config.batch);
    Rng rng(derive_seed(config.seed ^ 0x5b1a, s));
    torch::manual_seed(derive_seed(config.seed ^ 0x70c4, s));
    optimizer.zero_grad();
    const AlloLoss loss = allo_loss(model, batch, draw_split(config, rng), config.kl_weight, /*sample=*/true);
    if (!std::isfinite(loss.total.item<double>())) throw Error("training diverged at step " + std::to_string(at) + " (loss is not finite)");
    loss.total.backward();
    optimizer.step();
    return loss.terms;
  };
  run_training_loop(schedule, step, trained_seconds, train_step, validate, [&] { save(checkpoint_path, true); }, fs::exists(checkpoint_path));
  save(options.run_dir + "/final.pt", false);
  result.step = step;
  result.seconds = std::chrono::duration<double>(Clock::now() - begin).count();
  return result;
}

}  // namespace haif::training
