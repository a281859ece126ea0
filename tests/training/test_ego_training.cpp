// The egocentric trainer: a tiny model overfits a tiny dataset, resuming continues exactly where
// the run stopped, and a run folder is never silently overwritten.
#include <torch/torch.h>

#include <filesystem>
#include <fstream>

#include <catch2/catch.hpp>

#include "haif/core/error.hpp"
#include "haif/core/files.hpp"
#include "haif/models/checkpoint.hpp"
#include "haif/models/checkpoint_info.hpp"
#include "haif/training/collector.hpp"
#include "haif/training/ego_evaluation.hpp"
#include "haif/training/ego_trainer.hpp"
#include "learning_support.hpp"
#include "run_support.hpp"
#include "test_support.hpp"

using namespace haif;
using namespace haif::training;
namespace fs = std::filesystem;

namespace {

std::string ego_training_scratch(const std::string& name) { return test::scratch_path("ego_training/" + name); }

// Two 2x2 mazes of 4-tile rooms, 60 steps each: seconds to collect.
const std::string& tiny_dataset() {
  static const std::string dir = [] {
    const std::string d = ego_training_scratch("data");
    CollectConfig c;
    c.rooms_rows = 2;
    c.rooms_cols = 2;
    c.room_widths = {4};
    c.mazes_per_width = 2;
    c.steps = 60;
    c.policies = {BehaviourKind::ForwardRandom};
    collect_dataset(c, d, 2, false);
    return d;
  }();
  return dir;
}

models::EgoModelConfig tiny_model() {
  models::EgoModelConfig m;
  m.architecture = "tile";
  m.channels = {16, 8};
  m.latent = 16;
  m.lstm_hidden = 32;
  m.posterior_hidden = 32;
  m.decoder_hidden = 32;
  m.image_output = "sigmoid";
  m.collision_output = "sigmoid";
  return m;
}

EgoTrainConfig tiny_ego_train(int steps) {
  EgoTrainConfig t;
  t.steps = steps;
  t.batch = 8;
  t.window = 10;
  t.open_loop_context = 5;
  t.learning_rate = 3e-3;
  t.validation_percent = 0;
  t.validation_batches = 1;
  t.validate_every = 1000;
  t.checkpoint_every = 1000;
  t.log_every = 5;
  return t;
}

RunOptions ego_run_options(const std::string& run, bool resume) { return test::quiet_run_options(run, resume, tiny_dataset()); }

}  // namespace

TEST_CASE("a tiny model overfits a tiny dataset", "[training][ego]") {
  const std::string run = ego_training_scratch("overfit");
  train_ego(tiny_model(), tiny_ego_train(300), ego_run_options(run, false));
  const auto records = test::training_records(run);
  REQUIRE(records.size() >= 2);
  const double first = records.front()["image"].get<double>();
  const double last = records.back()["image"].get<double>();
  INFO("image loss " << first << " -> " << last);
  CHECK(last * 10.0 <= first);
  CHECK(fs::exists(run + "/final.pt"));
  CHECK_FALSE(models::load_checkpoint<models::EgocentricModel>(run + "/final.pt").has_optimizer);
}

TEST_CASE("resuming continues from the saved step and optimizer state", "[training][ego]") {
  const std::string straight = ego_training_scratch("straight"), pieces = ego_training_scratch("pieces");
  train_ego(tiny_model(), tiny_ego_train(20), ego_run_options(straight, false));
  train_ego(tiny_model(), tiny_ego_train(10), ego_run_options(pieces, false));
  const RunResult resumed = train_ego(tiny_model(), tiny_ego_train(20), ego_run_options(pieces, true));
  CHECK(resumed.step == 20);
  const auto a = models::load_checkpoint<models::EgocentricModel>(straight + "/checkpoint.pt");
  const auto b = models::load_checkpoint<models::EgocentricModel>(pieces + "/checkpoint.pt");
  CHECK(a.step == 20);
  CHECK(b.step == 20);
  const auto pa = a.model->parameters(), pb = b.model->parameters();
  REQUIRE(pa.size() == pb.size());
  for (std::size_t i = 0; i < pa.size(); ++i) CHECK(torch::equal(pa[i], pb[i]));
  // Without --resume, an existing run is never overwritten.
  CHECK_THROWS_AS(train_ego(tiny_model(), tiny_ego_train(20), ego_run_options(pieces, false)), UsageError);
}

TEST_CASE("final.pt is rebuilt byte for byte by the same recipe, wherever the data lies and however often it stopped", "[training][ego]") {
  const std::string straight = ego_training_scratch("bytes_straight"), pieces = ego_training_scratch("bytes_pieces"), moved = ego_training_scratch("moved_data");
  fs::remove_all(moved);
  fs::copy(tiny_dataset(), moved, fs::copy_options::recursive);
  train_ego(tiny_model(), tiny_ego_train(20), ego_run_options(straight, false));
  RunOptions elsewhere = ego_run_options(pieces, false);
  elsewhere.data_dir = moved;
  train_ego(tiny_model(), tiny_ego_train(10), elsewhere);
  elsewhere.resume = true;
  train_ego(tiny_model(), tiny_ego_train(20), elsewhere);
  CHECK(read_file(straight + "/final.pt") == read_file(pieces + "/final.pt"));
  // The time a run took stays with its last checkpoint, for the card.
  CHECK(models::check_checkpoint(straight + "/checkpoint.pt", models::ModelKind::egocentric).run.contains("trained_seconds"));
  CHECK_FALSE(models::check_checkpoint(straight + "/final.pt", models::ModelKind::egocentric).run.contains("trained_seconds"));
}

TEST_CASE("trainer configs are strict", "[training][ego]") {
  CHECK_THROWS_WITH(EgoTrainConfig::from_json(nlohmann::json{{"batchsize", 3}}), Catch::Matchers::Contains("batchsize"));
  CHECK_THROWS_AS(EgoTrainConfig::from_json(nlohmann::json{{"open_loop_context", 20}, {"window", 20}}), ConfigError);
  models::EgoModelConfig m;
  EgoTrainConfig t;
  CHECK_THROWS_WITH(read_ego_run_config(nlohmann::json{{"modle", {}}}, "c.json", m, t), Catch::Matchers::Contains("modle"));
  CHECK_THROWS_WITH(read_ego_run_config(nlohmann::json{{"model", {{"architecture", "vit"}}}}, "c.json", m, t),
                    Catch::Matchers::Contains("architecture"));
}

TEST_CASE("the evaluation scores every step ahead against copying the last frame", "[training][ego]") {
  torch::manual_seed(0);
  models::EgocentricModel model(tiny_model());
  const SequenceDataset data = SequenceDataset::load(tiny_dataset());
  EgoEvalOptions options;
  options.context = 5;
  options.horizon = 5;
  const EgoEvaluation result = evaluate_ego(model, data, options);
  CHECK(result.metrics["windows"] == 2 * 6);  // two sequences of 61 frames, windows of 10 from frame 1
  for (int k = 1; k <= 5; ++k) {
    const std::string s = std::to_string(k);
    CHECK(result.metrics["mse_ratio_" + s].get<double>() > 0.0);
    // The ratio is the model's error over copying the last frame (EgoScores has known-answer tests).
    CHECK(result.metrics["mse_ratio_" + s].get<double>() ==
          Approx(result.metrics["mse_" + s].get<double>() / result.metrics["mse_copy_last_" + s].get<double>()));
  }
  CHECK(result.strip.width == 5 * 56);
  CHECK(result.strip.height == 2 * 56);
}
