// Place sequences and the allocentric trainer: collected place sequences never leave their room,
// place walks start in a corridor and keep to one room and its corridors,
// a tiny model overfits a tiny place dataset, resuming repeats the uninterrupted run, configs are
// strict, and the place evaluation scores every width and kind of room difference.
#include <torch/torch.h>

#include <filesystem>
#include <fstream>
#include <set>

#include <catch2/catch.hpp>

#include "haif/core/error.hpp"
#include "haif/core/progress.hpp"
#include "haif/env/maze.hpp"
#include "haif/models/checkpoint.hpp"
#include "haif/models/place_model.hpp"
#include "haif/training/allo_loss.hpp"
#include "haif/training/allo_trainer.hpp"
#include "haif/training/collector.hpp"
#include "haif/training/ego_dataset.hpp"
#include "haif/training/place_evaluation.hpp"
#include "learning_support.hpp"
#include "run_support.hpp"
#include "test_support.hpp"

using namespace haif;
using namespace haif::training;
namespace fs = std::filesystem;

namespace {

std::string allo_training_scratch(const std::string& name) { return test::scratch_path("allo_training/" + name); }

CollectConfig place_collect_config() {
  CollectConfig c;
  c.rooms_rows = 2;
  c.rooms_cols = 2;
  c.room_widths = {4};
  c.mazes_per_width = 2;
  c.sequences_per_maze = 3;
  c.steps = 11;
  c.start = "room";
  c.policies = {BehaviourKind::RoomWalk};
  return c;
}

const std::string& tiny_places() {
  static const std::string dir = [] {
    const std::string d = allo_training_scratch("places");
    collect_dataset(place_collect_config(), d, 2, false);
    return d;
  }();
  return dir;
}

AlloTrainConfig tiny_allo_train(int steps) {
  AlloTrainConfig t;
  t.steps = steps;
  t.batch = 4;
  t.views = 12;
  t.min_query = 3;
  t.max_query = 6;
  t.learning_rate = 5e-3;
  t.validation_batches = 1;
  t.validate_every = 1000;
  t.checkpoint_every = 1000;
  t.log_every = 10;
  return t;
}

PlaceStreamConfig tiny_stream() {
  PlaceStreamConfig p;
  p.rooms_rows = 2;
  p.rooms_cols = 2;
  p.room_widths = {4};
  return p;
}

RunOptions allo_run_options(const std::string& run, bool resume, const std::string& data = "") { return test::quiet_run_options(run, resume, data); }

}  // namespace

TEST_CASE("collected place sequences stay inside the room they start in", "[training][allo]") {
  const SequenceDataset data = SequenceDataset::load(tiny_places());
  REQUIRE(data.sequences().size() == 6);  // 2 mazes x 3 sequences
  int moved = 0;
  for (const Sequence& s : data.sequences()) {
    REQUIRE(s.frames() == 12);
    CHECK(s.rooms[0] >= 0);
    for (int t = 1; t < s.frames(); ++t) {
      CHECK(s.rooms[static_cast<std::size_t>(t)] == s.rooms[0]);
      if (s.poses[t * 3] != s.poses[0] || s.poses[t * 3 + 1] != s.poses[1]) ++moved;
    }
  }
  CHECK(moved > 0);  // the walk walks, not only turns
  // Sequences of one maze are different walks.
  CHECK(data.sequences()[0].images != data.sequences()[1].images);
  CHECK(data.sequences()[0].maze_seed == data.sequences()[2].maze_seed);
  CHECK(data.sequences()[0].maze_seed != data.sequences()[3].maze_seed);
  // Collection is deterministic.
  const std::string again = allo_training_scratch("places_again");
  collect_dataset(place_collect_config(), again, 1, false);
  CHECK(load_manifest(again)["shards"] == load_manifest(tiny_places())["shards"]);
}

TEST_CASE("place walks start in a corridor, walk into the room they face and never enter another", "[training][allo]") {
  PlaceStreamConfig mixed = tiny_stream();
  mixed.walks = {BehaviourKind::RoomWalk, BehaviourKind::PlaceWalk};
  const PlaceStream stream(mixed, 40, /*validation=*/false);
  int place_walks = 0, room_walks = 0, corridor_frames = 0, entered = 0;
  for (std::uint64_t i = 0; i < 40; ++i) {
    const Sequence s = stream.sequence(7, i);
    REQUIRE(s.frames() == 40);
    std::set<int> rooms;
    for (const auto room : s.rooms)
      if (room >= 0) rooms.insert(room);
    CHECK(rooms.size() <= 1);  // one room, whatever the walk
    if (s.policy == static_cast<int>(BehaviourKind::RoomWalk)) {
      ++room_walks;
      CHECK(s.rooms[0] >= 0);
      continue;
    }
    REQUIRE(s.policy == static_cast<int>(BehaviourKind::PlaceWalk));
    ++place_walks;
    CHECK(s.rooms[0] == -1);  // the maze's start, in a corridor
    // Straight in: the first room cell comes within a corridor's length of forward steps.
    int first_room = -1;
    for (int t = 0; t < s.frames() && first_room < 0; ++t)
      if (s.rooms[static_cast<std::size_t>(t)] >= 0) first_room = t;
    if (first_room >= 0 && first_room <= 5) ++entered;
    for (const auto room : s.rooms) corridor_frames += room < 0;
  }
  CHECK(place_walks > 10);
  CHECK(room_walks > 10);
  CHECK(entered == place_walks);
  CHECK(corridor_frames > place_walks * 3);  // the corridors are walked, not only the start
  // One walk draws nothing more: the stream of earlier runs is unchanged.
  const PlaceStream plain(tiny_stream(), 12, false);
  CHECK(plain.sequence(7, 0).policy == static_cast<int>(BehaviourKind::RoomWalk));
  CHECK(tiny_stream().to_json().contains("walks") == false);
  CHECK(PlaceStreamConfig::from_json(mixed.to_json()).to_json() == mixed.to_json());
}

TEST_CASE("place batches are in the frame of their first view", "[training][allo]") {
  const SequenceDataset data = SequenceDataset::load(tiny_places());
  const PlaceBatch batch = make_place_batch({&data.sequences()[0], &data.sequences()[1]}, {0, 3}, 8);
  CHECK(batch.images.sizes() == torch::IntArrayRef({2, 8, 3, 56, 56}));
  CHECK(batch.poses[0][0].abs().sum().item<int64_t>() == 0);
  CHECK(batch.poses[1][0].abs().sum().item<int64_t>() == 0);
  CHECK_THROWS_AS(make_place_batch({&data.sequences()[0]}, {6}, 8), Error);  // runs past the end
}

TEST_CASE("a tiny allocentric model overfits a tiny place dataset", "[training][allo]") {
  const std::string run = allo_training_scratch("overfit");
  train_allo(test::tiny_allo_model(), tiny_allo_train(250), tiny_stream(), allo_run_options(run, false, tiny_places()));
  const auto records = test::training_records(run);
  REQUIRE(records.size() >= 2);
  const double first = records.front()["mse"].get<double>();
  const double last = records.back()["mse"].get<double>();
  INFO("mse " << first << " -> " << last);
  CHECK(last * 4.0 <= first);
  CHECK_FALSE(models::load_checkpoint<models::AllocentricModel>(run + "/final.pt").has_optimizer);
  CHECK(models::load_checkpoint<models::AllocentricModel>(run + "/checkpoint.pt").run["data"]["source"] == "dataset");
}

TEST_CASE("resuming an allocentric run repeats the uninterrupted run", "[training][allo]") {
  const std::string straight = allo_training_scratch("straight"), pieces = allo_training_scratch("pieces");
  train_allo(test::tiny_allo_model(), tiny_allo_train(8), tiny_stream(), allo_run_options(straight, false));
  train_allo(test::tiny_allo_model(), tiny_allo_train(4), tiny_stream(), allo_run_options(pieces, false));
  const RunResult resumed = train_allo(test::tiny_allo_model(), tiny_allo_train(8), tiny_stream(), allo_run_options(pieces, true));
  CHECK(resumed.step == 8);
  const auto a = models::load_checkpoint<models::AllocentricModel>(straight + "/checkpoint.pt");
  const auto b = models::load_checkpoint<models::AllocentricModel>(pieces + "/checkpoint.pt");
  const auto pa = a.model->parameters(), pb = b.model->parameters();
  REQUIRE(pa.size() == pb.size());
  for (std::size_t i = 0; i < pa.size(); ++i) CHECK(torch::equal(pa[i], pb[i]));
  CHECK(a.run["data"]["source"] == "generated");
  // A run resumes on the data it started with.
  CHECK_THROWS_WITH(train_allo(test::tiny_allo_model(), tiny_allo_train(12), tiny_stream(), allo_run_options(pieces, true, tiny_places())),
                    Catch::Matchers::Contains("without --data"));
  CHECK_THROWS_AS(train_allo(test::tiny_allo_model(), tiny_allo_train(8), tiny_stream(), allo_run_options(pieces, false)), UsageError);
}

TEST_CASE("allocentric configs and data are checked before a run folder appears", "[training][allo]") {
  CHECK_THROWS_WITH(AlloTrainConfig::from_json(nlohmann::json{{"view", 3}}), Catch::Matchers::Contains("view"));
  CHECK_THROWS_AS(AlloTrainConfig::from_json(nlohmann::json{{"views", 10}, {"min_query", 5}, {"min_context", 6}}), ConfigError);
  CHECK_THROWS_AS(AlloTrainConfig::from_json(nlohmann::json{{"context_distribution", "normal"}}), ConfigError);
  CHECK_THROWS_WITH(PlaceStreamConfig::from_json(nlohmann::json{{"first_maze_seed", 99990}}), Catch::Matchers::Contains("held-out"));
  CHECK_THROWS_WITH(PlaceStreamConfig::from_json(nlohmann::json{{"walks", {"room_walk", "corridor"}}}), Catch::Matchers::Contains("unknown walk 'corridor'"));
  CHECK_THROWS_WITH(PlaceStreamConfig::from_json(nlohmann::json{{"walks", {"bounce"}}}), Catch::Matchers::Contains("room_walk or place_walk"));
  CHECK_THROWS_WITH(PlaceStreamConfig::from_json(nlohmann::json{{"walks", nlohmann::json::array()}}), Catch::Matchers::Contains("at least one walk"));
  models::AlloModelConfig m;
  AlloTrainConfig t;
  PlaceStreamConfig p;
  CHECK_THROWS_WITH(read_allo_run_config(nlohmann::json{{"place", {}}}, "c.json", m, t, p), Catch::Matchers::Contains("place"));
  CHECK_THROWS_WITH(models::AlloModelConfig::from_json(nlohmann::json{{"grid", 26}}), Catch::Matchers::Contains("odd"));
  // Place sequences of 12 frames cannot give windows of 40 views.
  const std::string run = allo_training_scratch("too_short");
  AlloTrainConfig long_views = tiny_allo_train(2);
  long_views.views = 40;
  CHECK_THROWS_WITH(train_allo(test::tiny_allo_model(), long_views, tiny_stream(), allo_run_options(run, false, tiny_places())),
                    Catch::Matchers::Contains("shorter than train.views"));
  CHECK_FALSE(fs::exists(run));
}

TEST_CASE("the context/query split follows its configured ranges", "[training][allo]") {
  AlloTrainConfig config;  // 40 views, context 1..35, 5..14 queries
  for (const std::string distribution : {"uniform", "log_uniform"}) {
    config.context_distribution = distribution;
    Rng rng(3);
    int few = 0;
    for (int i = 0; i < 2000; ++i) {
      const QuerySplit split = draw_split(config, rng);
      CHECK((split.context >= 1 && split.context <= 35));
      CHECK((split.queries.size() >= 5 && split.queries.size() <= 14));
      std::set<int64_t> distinct(split.queries.begin(), split.queries.end());
      CHECK(distinct.size() == split.queries.size());
      few += split.context <= 3;
    }
    // log-uniform trains beliefs of a few views far more often (log 4 / log 36 = 39 % vs 3 / 35).
    if (distribution == "uniform") CHECK(few < 300);
    if (distribution == "log_uniform") CHECK(few > 600);
  }
}

TEST_CASE("the place evaluation covers every width and kind of room difference", "[training][allo]") {
  CHECK(views_to_plateau({0.05, 0.02, 0.011, 0.0102, 0.01}, 0.1) == 3);
  CHECK(views_to_plateau({0.05, 0.05}, 0.1) == 1);
  torch::manual_seed(0);
  models::PlaceModel model(models::AllocentricModel(test::tiny_allo_model()).ptr());
  PlaceEvalConfig config;
  config.room_widths = {4, 5};
  config.mazes = 1;
  config.runs = 2;
  config.views = 6;
  config.confusion_pairs = 2;
  const PlaceEvalResult result = evaluate_places(model, config, false);
  REQUIRE(result.curves.size() == 2);
  for (const auto& c : result.curves) {
    CHECK(c.runs == 2);
    CHECK(c.mse.size() == 6);
    CHECK(c.mean_view_baseline > 0.0);
  }
  for (const char* kind : {"colour", "shape", "white_tile"}) CHECK(result.confusion.at(kind).trials > 0);
  const nlohmann::json j = result.to_json();
  for (const char* key : {"mse_unvisited_after_3", "mse_unvisited_after_15", "views_to_plateau", "room_confusion_colour",
                          "room_confusion_shape", "room_confusion_white_tile"}) {
    CHECK(j.contains(key));
  }
  CHECK(j["mse_unvisited_after_3"].contains("4"));
  CHECK(j["mse_unvisited_after_15"]["4"].is_null());  // only 6 views
  CHECK(result.curve_csv().rfind("width,views,mse_unvisited,runs\n", 0) == 0);
  // Part 3: every pose after the first of each place walk is scored, in a room or a corridor.
  CHECK(result.place_walks.walks == 4);
  std::int64_t scored = 0;
  for (const GainSums* g : {&result.place_walks.room, &result.place_walks.corridor}) scored += g->poses();
  CHECK(scored == 4 * 5);
  CHECK(result.place_walks.corridor.samples[0] > 0);  // walks start in a corridor
  CHECK(j["place_walks"]["corridor"]["precision_gain"].size() == kSeenBuckets);
  // The same config gives the same numbers.
  const PlaceEvalResult again = evaluate_places(model, config, false);
  CHECK(again.curves[0].mse == result.curves[0].mse);
  CHECK(again.place_walks.to_json() == result.place_walks.to_json());
}

TEST_CASE("the shipped place model predicts corridor views and gains less at poses it has seen, in rooms and corridors", "[training][allo][weights]") {
  models::PlaceModel model(test::source_dir() + "/weights/allo.pt");
  PlaceEvalConfig config;
  config.room_widths = {4, 5};
  config.mazes = 4;
  config.runs = 2;
  config.first_maze_seed = 99000;  // validation mazes
  ProgressBar bar("", 0, false);
  const PlaceWalkGains gains = evaluate_place_walks(model, config, bar);
  for (const auto* g : {&gains.room, &gains.corridor}) {
    const bool room = g == &gains.room;
    INFO((room ? "room" : "corridor"));
    const nlohmann::json j = g->to_json();
    INFO(j.dump());
    REQUIRE(g->samples[0] > 0);
    REQUIRE(g->samples[3] > 0);
    // The gain falls as a pose becomes known and never reaches a new place's.
    CHECK(j["precision_gain"][3].get<double>() < j["precision_gain"][0].get<double>());
    CHECK(j["precision_gain"][0].get<double>() < j["prior_precision_gain"].get<double>());
    CHECK(j["kl_gain"][3].get<double>() < j["kl_gain"][0].get<double>());
    CHECK(j["kl_gain"][0].get<double>() < j["prior_kl_gain"].get<double>());
    // A view of the place's corridors is predicted, not guessed (the model trained inside rooms
    // alone erred 0.027 there, the mean-view baseline 0.045).
    CHECK(j["view_error"][0].get<double>() < 0.01);
  }
}
