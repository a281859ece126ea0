// The view reader and its trainer: labels are what the exact render showed (the symbolic view,
// the agent's cell Empty, a dropped frame unseen), a few hundred steps on 2x2 mazes learn to read
// the cells far above the majority class, a resumed run repeats the uninterrupted one, the same
// seed gives the same weights, and configs are strict.
#include <torch/torch.h>

#include <catch2/catch.hpp>

#include "haif/core/error.hpp"
#include "haif/core/files.hpp"
#include "haif/env/environment.hpp"
#include "haif/env/maze.hpp"
#include "haif/models/checkpoint.hpp"
#include "haif/models/view_reader.hpp"
#include "haif/models/view_reader_model.hpp"
#include "haif/training/view_evaluation.hpp"
#include "haif/training/view_trainer.hpp"
#include "learning_support.hpp"
#include "run_support.hpp"
#include "test_support.hpp"

using namespace haif;
using namespace haif::training;

namespace {

std::string view_scratch(const std::string& name) { return test::scratch_path("view_training/" + name); }

ViewTrainConfig tiny_view_train(int steps) {
  ViewTrainConfig t;
  t.steps = steps;
  t.batch = 32;
  t.layouts = {"2x2"};
  t.room_widths = {4};
  t.perturb = {"none", "moderate"};
  t.mazes = 40;
  t.validation_mazes = 10;
  t.validation_batches = 2;
  t.validate_every = 1000;
  t.checkpoint_every = 1000;
  t.log_every = 10;
  t.learning_rate = 0.003;
  return t;
}

models::ViewReaderConfig tiny_view_model() {
  models::ViewReaderConfig c;
  c.channels = 16;
  c.context_layers = 1;
  return c;
}

RunOptions view_run_options(const std::string& run, bool resume) { return test::quiet_run_options(run, resume); }

}  // namespace

TEST_CASE("view labels are the exact render's cells: the symbolic view, the agent's cell Empty, a dropped frame unseen", "[training][view]") {
  ViewTrainConfig config = tiny_view_train(1);
  config.perturb = {"none", "drop=1"};
  config.views_per_walk = 1;
  config.max_burn_in = 0;
  const ViewBatch exact = draw_view_batch(config, 7, 0, 1, 1, 0);
  const ViewBatch dropped = draw_view_batch(config, 7, 0, 1, 1, 1);
  // With no burn-in the one view is the maze's first observation.
  env::MazeConfig maze;
  maze.rooms_rows = 2;
  maze.rooms_cols = 2;
  maze.room_tiles = 4;
  maze.room_colours = {env::Colour::Red, env::Colour::Green, env::Colour::Blue, env::Colour::Purple, env::Colour::Yellow, env::Colour::Grey};
  env::Environment environment(env::generate_maze(maze, 0));
  const env::Observation& first = environment.reset();
  REQUIRE(std::equal(first.rgb.begin(), first.rgb.end(), exact.images.begin()));
  int shown = 0;
  for (int i = 0; i < env::kViewTiles; ++i) {
    for (int j = 0; j < env::kViewTiles; ++j) {
      const std::int64_t label = exact.labels[static_cast<std::size_t>(j * 7 + i)];
      const std::int64_t dark = dropped.labels[static_cast<std::size_t>(j * 7 + i)];
      if (i == 3 && j == 6) {
        CHECK(label == models::view_reader_class(env::Object::Empty));
        CHECK(dark == label);
        continue;
      }
      CHECK(label == models::view_reader_class(static_cast<env::Object>(first.symbolic_cell(i, j)[0])));
      CHECK(dark == models::view_reader_class(env::Object::Unseen));
      shown += label != models::view_reader_class(env::Object::Unseen);
    }
  }
  CHECK(shown > 10);
  CHECK(std::all_of(dropped.images.begin(), dropped.images.end(), [](std::uint8_t b) { return b == 0; }));
}

TEST_CASE("a few hundred steps learn to read the cells of exact and moderately perturbed views", "[training][view]") {
  const std::string run = view_scratch("learn");
  train_view(tiny_view_model(), tiny_view_train(300), view_run_options(run, false));
  const models::ViewReader reader(run + "/final.pt");
  ViewEvalConfig eval;
  eval.first_maze_seed = 40;  // the validation mazes
  eval.mazes = 10;
  eval.walks = 6;
  const std::vector<ViewLevelScore> scores = evaluate_view_reader(reader, tiny_view_train(1), eval);
  REQUIRE(scores.size() == 2);
  for (const ViewLevelScore& s : scores) {
    INFO(s.perturb << ": " << s.right << " of " << s.cells << " cells, " << s.shown_right << " of " << s.shown << " shown");
    // The majority class (unseen) is about half the cells; a reader that guessed it would score
    // 0 on the shown ones.
    CHECK(static_cast<double>(s.shown_right) >= 0.95 * static_cast<double>(s.shown));
    CHECK(static_cast<double>(s.walls_read_open) <= 0.02 * static_cast<double>(s.walls));
  }
  const auto records = test::training_records(run);
  REQUIRE(records.size() >= 2);
  CHECK(records.back()["objects"].get<double>() * 5.0 < records.front()["objects"].get<double>());
}

TEST_CASE("a resumed view-reader run repeats the uninterrupted run, and the same seed the same weights", "[training][view]") {
  const std::string straight = view_scratch("straight"), again = view_scratch("again"), pieces = view_scratch("pieces");
  train_view(tiny_view_model(), tiny_view_train(12), view_run_options(straight, false));
  train_view(tiny_view_model(), tiny_view_train(12), view_run_options(again, false));
  train_view(tiny_view_model(), tiny_view_train(6), view_run_options(pieces, false));
  CHECK(train_view(tiny_view_model(), tiny_view_train(12), view_run_options(pieces, true)).step == 12);
  CHECK(read_file(straight + "/final.pt") == read_file(again + "/final.pt"));
  CHECK(read_file(straight + "/final.pt") == read_file(pieces + "/final.pt"));
  // Another kind of checkpoint is refused by name.
  CHECK_THROWS_WITH(models::load_checkpoint<models::EgocentricModel>(straight + "/final.pt"), Catch::Matchers::Contains("not an egocentric-model checkpoint"));
}

TEST_CASE("view-reader configs are checked before a run folder appears", "[training][view]") {
  CHECK_THROWS_WITH(ViewTrainConfig::from_json(nlohmann::json{{"layouts", {"3by3"}}}), Catch::Matchers::Contains("expected ROWSxCOLS"));
  CHECK_THROWS_WITH(ViewTrainConfig::from_json(nlohmann::json{{"layouts", {"0x3"}}}), Catch::Matchers::Contains("1..10"));
  CHECK_THROWS_WITH(ViewTrainConfig::from_json(nlohmann::json{{"perturb", {"noise=80"}}}), Catch::Matchers::Contains("noise=80 is outside 0..64"));
  CHECK_THROWS_WITH(ViewTrainConfig::from_json(nlohmann::json{{"perturb", nlohmann::json::array()}}), Catch::Matchers::Contains("at least one level"));
  CHECK_THROWS_WITH(ViewTrainConfig::from_json(nlohmann::json{{"room_widths", {2}}}), Catch::Matchers::Contains("3..12"));
  CHECK_THROWS_WITH(ViewTrainConfig::from_json(nlohmann::json{{"first_maze_seed", 99990}}), Catch::Matchers::Contains("held-out"));
  CHECK_THROWS_WITH(ViewTrainConfig::from_json(nlohmann::json{{"view_per_walk", 3}}), Catch::Matchers::Contains("view_per_walk"));
  CHECK_THROWS_WITH(models::ViewReaderConfig::from_json(nlohmann::json{{"channels", 0}}), Catch::Matchers::Contains("model.channels"));
  const std::string run = view_scratch("refused");
  ViewTrainConfig bad = tiny_view_train(2);
  bad.perturb = {"moderate,noise=99"};
  CHECK_THROWS_AS(train_view(tiny_view_model(), bad, view_run_options(run, false)), ConfigError);
  CHECK_FALSE(std::filesystem::exists(run));
}
