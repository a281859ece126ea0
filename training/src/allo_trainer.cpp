#include "haif/training/allo_trainer.hpp"

#include <memory>

#include <torch/torch.h>

#include "haif/core/config.hpp"
#include "haif/core/error.hpp"
#include "haif/core/knobs.hpp"
#include "haif/training/allo_loss.hpp"
#include "haif/training/ego_dataset.hpp"
#include "haif/training/place_data.hpp"
#include "train_session.hpp"

namespace haif::training {
namespace {

// The field table of the allocentric trainer's own keys (section "train", beside the session's).
template <class Config, class Visit>
void for_each_allo_knob(Config& c, Visit&& visit) {
  visit("views", c.views, knobs::closed(2, 1000, "must be in 2..1000"));
  visit("min_context", c.min_context, knobs::at_least(1, "must be in 1..views - min_query"));  // and <= views - min_query, below
  visit("context_distribution", c.context_distribution, knobs::one_of({"uniform", "log_uniform"}));
  visit("min_query", c.min_query, knobs::at_least(1, "need 1 <= min_query <= max_query <= views"));
  visit("max_query", c.max_query, knobs::anything());  // in min_query..views, below
  visit("kl_weight", c.kl_weight, knobs::at_least(0, "must be >= 0"));
}

}  // namespace

void AlloTrainConfig::validate() const {
  validate_session();
  for_each_allo_knob(*this, knobs::Checker{"train."});
  require_config(max_query >= min_query && max_query <= views, "train.max_query",
                 "need 1 <= min_query <= max_query <= views, got " + std::to_string(max_query));
  require_config(min_context <= views - min_query, "train.min_context", "must be in 1..views - min_query, got " + std::to_string(min_context));
}

AlloTrainConfig AlloTrainConfig::from_json(const nlohmann::json& object, const std::string& where) {
  AlloTrainConfig c;
  ConfigReader r(object, where);
  c.read_session(r);
  knobs::Reader read(r);
  for_each_allo_knob(c, read);
  read.finish();
  c.validate();
  return c;
}

nlohmann::json AlloTrainConfig::to_json() const {
  nlohmann::json out = nlohmann::json::object();
  for_each_allo_knob(*this, knobs::Writer{out});
  write_session(out);
  return out;
}

void read_allo_run_config(const nlohmann::json& file, const std::string& where, models::AlloModelConfig& model,
                          AlloTrainConfig& train, PlaceStreamConfig& places) {
  ConfigReader top(file, where);
  top.section("model", model);
  top.section("train", train);
  top.section("places", places);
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

// The loss of REFERENCE.md §2.3 on batches of a PlaceSource.
class AlloBatches final : public BatchLoss<models::AllocentricModel> {
 public:
  AlloBatches(const AlloTrainConfig& config, const PlaceStreamConfig& places, const std::string& data_dir)
      : config_(config), places_(places), data_dir_(data_dir), source_(places, config, data_dir) {}

  StepLoss training_loss(models::AllocentricModel& model, std::int64_t step) override {
    const auto s = static_cast<std::uint64_t>(step);
    const PlaceBatch batch = source_.batch(false, config_.seed, s * static_cast<std::uint64_t>(config_.batch), config_.batch);
    Rng rng(derive_seed(config_.seed ^ 0x5b1a, s));
    torch::manual_seed(derive_seed(config_.seed ^ 0x70c4, s));
    AlloLoss loss = allo_loss(model, batch, draw_split(config_, rng), config_.kl_weight, /*sample=*/true);
    return {loss.total, loss.terms};
  }

  nlohmann::json validation_terms(models::AllocentricModel& model, int b) override {
    // The same validation batches and splits every time; the belief mean, as at run time.
    const std::uint64_t stream = 1u << 30 | static_cast<unsigned>(b);
    const PlaceBatch batch = source_.batch(true, config_.seed ^ 0x5eed, static_cast<std::uint64_t>(b) * config_.batch, config_.batch);
    Rng rng(derive_seed(config_.seed, stream));
    return allo_loss(model, batch, draw_split(config_, rng), config_.kl_weight, /*sample=*/false).terms;
  }

  nlohmann::json describe_data() const override { return source_.describe(data_dir_, places_); }

 private:
  AlloTrainConfig config_;
  PlaceStreamConfig places_;
  std::string data_dir_;
  PlaceSource source_;
};

}  // namespace

RunResult train_allo(const models::AlloModelConfig& model_config, const AlloTrainConfig& config, const PlaceStreamConfig& places_in,
                     const RunOptions& options) {
  SessionSpec<models::AllocentricModel, AlloTrainConfig> spec;
  spec.label = "train allo";
  spec.run_kind = "allocentric";
  spec.rate_key = "sequences_per_s";
  spec.make_batches = [&](const AlloTrainConfig& c, const nlohmann::json* resumed_run) {
    PlaceStreamConfig places = places_in;
    if (resumed_run != nullptr) {
      // A run continues on the data it started with.
      const nlohmann::json& data = resumed_run->at("data");
      if (data.value("source", "") == "generated") {
        if (!options.data_dir.empty()) throw UsageError(options.run_dir + " trained on generated place sequences; resume it without --data");
        places = PlaceStreamConfig::from_json(data["places"], "checkpoint places");
      } else if (options.data_dir != data.value("dir", "")) {
        throw UsageError(options.run_dir + " trained on " + data.value("dir", "?") + "; resume it with --data " + data.value("dir", "?"));
      }
    }
    places.validate();
    return std::make_unique<AlloBatches>(c, places, options.data_dir);
  };
  return run_session(spec, model_config, config, options);
}

RunResult train_allo(const TrainRequest& request) {
  models::AlloModelConfig model;
  AlloTrainConfig train;
  PlaceStreamConfig places;
  if (!request.config_path.empty()) read_allo_run_config(load_json_file(request.config_path), request.config_path, model, train, places);
  train.apply_budget(request);
  train.validate();
  return train_allo(model, train, places, request.run);
}

}  // namespace haif::training
