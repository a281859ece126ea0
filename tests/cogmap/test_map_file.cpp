#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <string>

#include "haif/cogmap/cognitive_map.hpp"
#include "haif/cogmap/synthetic_tour.hpp"
#include "haif/core/config.hpp"
#include "haif/core/error.hpp"
#include "haif/core/files.hpp"
#include "test_support.hpp"

using namespace haif::cogmap;

namespace {

CognitiveMap toured_map() {
  CognitiveMap map;
  const std::vector<TourStep> tour = snake_tour(2, 3, 2, 16, 11);
  for (std::size_t i = 0; i < tour.size(); ++i) {
    map.on_step(tour[i].odometry, tour[i].place ? &*tour[i].place : nullptr);
    if (i == tour.size() / 3) map.remember_observation("white_tile");
  }
  return map;
}

std::string temp_path(const std::string& name) {
  static const std::string dir = haif::test::scratch_dir("cogmap");
  return dir + "/" + name;
}

std::string load_error(const std::string& text) {
  const std::string path = temp_path("bad.json");
  haif::write_file_atomic(path, text);
  try {
    CognitiveMap::load(path);
  } catch (const haif::FormatError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST_CASE("a closed link stays closed through save and load", "[cogmap][map_file]") {
  CognitiveMap map = toured_map();
  REQUIRE_FALSE(map.experiences().links().empty());
  const Link first = map.experiences().links().front();
  REQUIRE(map.close_link(first.a, first.b));
  const std::string path = temp_path("closed_link.json");
  map.save(path);
  const CognitiveMap loaded = CognitiveMap::load(path);
  CHECK(loaded.experiences().links().front().closed);
  CHECK(loaded.to_text() == map.to_text());
  CHECK_FALSE(toured_map().experiences().links().front().closed);
}

TEST_CASE("save then load then save is byte-identical", "[cogmap][map_file]") {
  const CognitiveMap map = toured_map();
  REQUIRE(map.experiences().size() == 6);
  const std::string path = temp_path("map.json");
  map.save(path);
  const std::string first = haif::read_file(path);
  const CognitiveMap loaded = CognitiveMap::load(path);
  CHECK(loaded.to_text() == first);
  CHECK(loaded.current() == map.current());
  CHECK(loaded.experiences().links().size() == map.experiences().links().size());
  CHECK(loaded.places_with_observation("white_tile") == map.places_with_observation("white_tile"));
  CHECK(loaded.route_to(0).places == map.route_to(0).places);
  // Templates survive exactly: the same descriptor matches the same cell with the same score.
  const std::vector<float> t = map.view_cells().template_of(3);
  CHECK(loaded.view_cells().match(t)->cell == map.view_cells().match(t)->cell);
  CHECK(loaded.view_cells().score(3, t) == map.view_cells().score(3, t));
}

TEST_CASE("corrupt or truncated map files give a clear error", "[cogmap][map_file]") {
  const std::string good = toured_map().to_text();
  CHECK_THAT(load_error(good.substr(0, good.size() / 2)), Catch::Contains("truncated or corrupt"));
  CHECK_THAT(load_error(""), Catch::Contains("truncated or corrupt"));
  CHECK_THAT(load_error("[1, 2]"), Catch::Contains("expected an object"));
  auto edited = [&](const std::string& from, const std::string& to) {
    std::string text = good;
    const auto at = text.find(from);
    REQUIRE(at != std::string::npos);
    text.replace(at, from.size(), to);
    return load_error(text);
  };
  CHECK_THAT(edited("\"haif-cognitive-map\"", "\"haif-map\""), Catch::Contains("map.format"));
  CHECK_THAT(edited("\"version\": 1", "\"version\": 2"), Catch::Contains("version 2 is not supported"));
  CHECK_THAT(edited("\"visits\"", "\"visitz\""), Catch::Contains("unknown key \"visitz\""));
  CHECK_THAT(edited("\"a\": 0", "\"a\": 99"), Catch::Contains("map.links[0].a: must be in 0..5"));
  CHECK_THAT(edited("\"a\": 0", "\"a\": \"zero\""), Catch::Contains("expected an integer"));
  CHECK_THAT(edited("\"dimension\": 16", "\"dimension\": 15"), Catch::Contains("expected 15 values"));
  CHECK_THAT(edited("\"match_threshold\": 0.1", "\"match_threshold\": 7"), Catch::Contains("match_threshold"));
  CHECK_THAT(load_error("{\"format\": \"haif-cognitive-map\"}"), Catch::Contains("missing key \"version\""));
  try {
    CognitiveMap::load(temp_path("does_not_exist.json"));
    FAIL("no error");
  } catch (const haif::FormatError& e) {
    CHECK_THAT(std::string(e.what()), Catch::Contains("does_not_exist.json"));
  }
}

TEST_CASE("the cognitive map config is read strictly", "[cogmap][config]") {
  const auto config = CognitiveMapConfig::from_json(nlohmann::json{{"experiences", {{"relax_loops", 5}}}});
  CHECK(config.experiences.relax_loops == 5);
  CHECK(config.pose_cells.dim_xy == PoseCellConfig{}.dim_xy);
  CHECK_THROWS_WITH(CognitiveMapConfig::from_json(nlohmann::json{{"experiences", {{"relax_loop", 5}}}}),
                    Catch::Contains("relax_loop"));
  CHECK_THROWS_AS(CognitiveMapConfig::from_json(nlohmann::json{{"pose_cells", {{"excite_width", 4}}}}), haif::ConfigError);
  CHECK(CognitiveMapConfig::from_json(CognitiveMapConfig{}.to_json()).to_json() == CognitiveMapConfig{}.to_json());
}

TEST_CASE("a map whose view cells and experiences disagree is refused", "[cogmap][map_file]") {
  nlohmann::json doc = toured_map().to_json();
  doc["view_cells"]["cells"][0]["experiences"] = nlohmann::json::array();
  haif::write_file_atomic(temp_path("orphan.json"), doc.dump());
  CHECK_THROWS_WITH(CognitiveMap::load(temp_path("orphan.json")), Catch::Contains("map.view_cells.cells[0]"));
  doc = toured_map().to_json();
  doc["experiences"][2]["view_cells"] = nlohmann::json::array({0});
  haif::write_file_atomic(temp_path("crossed.json"), doc.dump());
  CHECK_THROWS_AS(CognitiveMap::load(temp_path("crossed.json")), haif::FormatError);
  doc = toured_map().to_json();
  doc["config"]["pose_cells"]["dim_xy"] = -3;
  haif::write_file_atomic(temp_path("dims.json"), doc.dump());
  CHECK_THROWS_WITH(CognitiveMap::load(temp_path("dims.json")), Catch::Contains("dim_xy"));
}

TEST_CASE("view cells and the experience graph save and load their own sections", "[cogmap][map_file]") {
  const CognitiveMap map = toured_map();
  const nlohmann::json doc = map.to_json();
  CHECK(doc["view_cells"] == map.view_cells().to_json());
  CHECK(doc["experiences"] == map.experiences().to_json()["experiences"]);
  CHECK(doc["links"] == map.experiences().to_json()["links"]);
  haif::ConfigReader root = haif::ConfigReader::for_file(doc, "m.json", "map");
  const ViewCells views = ViewCells::from_json(root.required("view_cells"), map.experiences().size(), map.config().view_cells);
  CHECK(views.to_json() == doc["view_cells"]);
  CHECK(views.score(2, map.view_cells().template_of(2)) == map.view_cells().score(2, map.view_cells().template_of(2)));
  const ExperienceMap graph = ExperienceMap::from_json(root, views.size(), map.config().experiences);
  CHECK(graph.to_json() == map.experiences().to_json());
  CHECK_THROWS_WITH(ViewCells::from_json(root.required("view_cells"), 0, map.config().view_cells),
                    Catch::StartsWith("m.json: map.view_cells.cells[0].experiences[0]: must be in 0..-1, got "));
}

TEST_CASE("a map saved by an earlier build loads and saves to the same bytes", "[cogmap][map_file]") {
  // The fuzz seed was written by `haif map build` before the sections moved into their classes.
  const std::string path = haif::test::source_dir() + "/tests/fuzz/corpus/cognitive_map/built_2x2.json";
  CHECK(CognitiveMap::load(path).to_text() == haif::read_file(path));
}
