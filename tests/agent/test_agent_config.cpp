#include <catch2/catch.hpp>

#include "haif/active/agent_config.hpp"
#include "haif/core/error.hpp"
#include "haif/core/files.hpp"
#include "test_support.hpp"

namespace haif {
namespace {

TEST_CASE("agent config overrides parse as JSON and unknown keys are named", "[agent][config]") {
  const active::AgentConfig c = active::load_agent_config("", {"lookahead=5", "collision_check=false", "fallbacks=[\"ego_push\"]"});
  CHECK(c.lookahead == 5);
  CHECK_FALSE(c.collision_check);
  CHECK(c.fallbacks == std::vector<active::Fallback>{active::Fallback::EgoPush});
  CHECK_THROWS_WITH(active::load_agent_config("", {"lookahed=5"}), Catch::Contains("lookahed"));
  CHECK_THROWS_AS(active::load_agent_config("", {"lookahead=0"}), ConfigError);
  CHECK_THROWS_AS(active::load_agent_config("", {"lookahead"}), UsageError);
  CHECK_THROWS_WITH(active::load_agent_config("", {"fallbacks=[\"panic\"]"}), Catch::Contains("panic"));
}

TEST_CASE("the authors preset is W1 (the model's information gain) only", "[agent][config]") {
  const active::AgentConfig a = active::load_agent_config("", {"preset=\"authors\""});
  CHECK(a.w_allo_model_gain == 1.0);
  CHECK(a.w_map_gain == 0.0);
  CHECK(a.w_ego_gain == 0.0);
  CHECK(a.w_allo_preference == 0.0);
  CHECK(a.lookahead == 5);
  // A preset is a starting point: keys after it still apply.
  CHECK(active::load_agent_config("", {"preset=authors", "lookahead=3"}).lookahead == 3);
  CHECK_THROWS_WITH(active::load_agent_config("", {"preset=mine"}), Catch::Contains("preset"));
}

TEST_CASE("the paper preset decides without decoded tiles, and refuses the knobs that read them", "[agent][config][paper]") {
  const active::AgentConfig p = active::load_agent_config("", {"preset=paper"});
  CHECK_FALSE(p.control_reads_tiles);
  // W1 is what the views would show over the floor the egocentric model predicts, beside the
  // place model's gain.
  CHECK(p.predicted.view_reach);
  CHECK(p.w_map_gain == 1.0);
  CHECK(p.w_allo_model_gain > 0.0);
  CHECK(p.w_ego_gain > 0.0);
  // Its routes run over the floor the egocentric model predicts, not the occupancy map.
  CHECK(p.routes_below_gain > 0.0);
  CHECK(p.commit_routes);
  // One place per room, the rooms read from the floor the egocentric model predicts.
  CHECK(p.place_boundary == active::PlaceBoundary::PredictedRoom);
  CHECK(p.relocation.method == active::RelocationMethod::PlaceModel);
  CHECK_THROWS_WITH(active::load_agent_config("", {"preset=paper", "predicted.view_reach=false"}), Catch::Contains("control_reads_tiles is false"));
  CHECK_NOTHROW(active::load_agent_config("", {"preset=paper", "predicted.view_reach=false", "w_map_gain=0"}));
  CHECK_THROWS_WITH(active::load_agent_config("", {"predicted.view_reach=true"}), Catch::Contains("predicted.view_reach"));
  for (const char* key : {"door_boundary=true", "place_boundary=room_floor", "relocation.method=map", "relocation.floor_colour=true"}) {
    INFO(key);
    CHECK_THROWS_WITH(active::load_agent_config("", {"preset=paper", key}), Catch::Contains("control_reads_tiles is false"));
  }
  CHECK_NOTHROW(active::load_agent_config("", {"preset=paper", "place_boundary=none"}));
  CHECK_NOTHROW(active::load_agent_config("", {"preset=paper", "place_boundary=prediction"}));  // the authors' boundary
  // The predicted floor is drawn only while control imagines without tiles.
  CHECK_THROWS_WITH(active::load_agent_config("", {"place_boundary=predicted_room"}), Catch::Contains("control_reads_tiles false"));
  CHECK_THROWS_WITH(active::load_agent_config("", {"preset=paper", "predicted.room_extent=1"}), Catch::Contains("expected 2..12"));
  CHECK_NOTHROW(active::load_agent_config("", {"preset=paper", "routes_below_gain=0"}));  // the ablation without routes
  // Turning on one cell for 6 decisions is a plateau under paper; the haif preset never asks.
  CHECK(p.plateau_after_turns == 6);
  CHECK(active::load_agent_config("", {}).plateau_after_turns == 0);
  CHECK_THROWS_WITH(active::load_agent_config("", {"preset=paper", "plateau_after_turns=-1"}), Catch::Contains("expected 0..100"));
  // A room cell needs its last probes' mean collision below 0.3 under paper.
  CHECK(p.predicted.room_floor_threshold == Approx(0.3));
  CHECK_THROWS_WITH(active::load_agent_config("", {"preset=paper", "predicted.room_floor_threshold=1.5"}), Catch::Contains("expected a probability in (0, 1)"));
  // The predicted world's knobs are read by no other world: set under decoded tiles, they are refused.
  CHECK_THROWS_WITH(active::load_agent_config("", {"predicted.room_extent=5"}), Catch::Contains("control_reads_tiles false"));
  CHECK_THROWS_WITH(active::load_agent_config("", {"preset=paper", "room_extent=5"}), Catch::Contains("predicted.room_extent"));
  // A remembered goal is reached over the cognitive map's places; over the floor is the ablation.
  CHECK(p.goal_route == active::GoalRoute::Places);
  CHECK(active::load_agent_config("", {}).goal_route == active::GoalRoute::Floor);
  CHECK_NOTHROW(active::load_agent_config("", {"preset=paper", "goal_route=floor"}));
  CHECK_THROWS_WITH(active::load_agent_config("", {"goal_route=places"}), Catch::Contains("control_reads_tiles false"));
  CHECK_THROWS_WITH(active::load_agent_config("", {"preset=paper", "goal_route=dijkstra"}), Catch::Contains("goal_route"));
}

TEST_CASE("the relocation's knobs live in one section: by the map for haif, by the place model for the authors", "[agent][config]") {
  const active::AgentConfig haif = active::load_agent_config("", {});
  CHECK(haif.relocation.floor_colour);
  CHECK(haif.relocation.recheck > 0.0);
  CHECK(haif.map_relocation());
  const active::AgentConfig authors = active::load_agent_config("", {"preset=authors"});
  CHECK_FALSE(authors.relocation.floor_colour);
  CHECK(authors.relocation.recheck == 0.0);
  CHECK(authors.relocation.poses_per_place == 3);
  CHECK_FALSE(authors.map_relocation());
  const active::AgentConfig set = active::load_agent_config("", {"relocation.floor_colour=false", "relocation.poses_per_place=2", "relocation.lookahead=3"});
  CHECK(set.relocation.poses_per_place == 2);
  CHECK(set.relocation.lookahead == 3);
  CHECK_FALSE(set.relocation.floor_colour);
  CHECK(active::load_agent_config("", {"relocation.method=place_model"}).relocation.method == active::RelocationMethod::PlaceModel);
  CHECK_THROWS_WITH(active::load_agent_config("", {"relocation.method=guess"}), Catch::Contains("agent.relocation.method"));
  CHECK_THROWS_WITH(active::load_agent_config("", {"relocation.recheck=1.5"}), Catch::Contains("relocation.recheck"));
  CHECK_THROWS_WITH(active::load_agent_config("", {"relocation.poses_per_place=0"}), Catch::Contains("relocation.poses_per_place"));
  CHECK_THROWS_WITH(active::load_agent_config("", {"relocation.lookahead=0"}), Catch::Contains("relocation.lookahead"));
  CHECK_THROWS_WITH(active::load_agent_config("", {"relocation.margin=-0.1"}), Catch::Contains("relocation.margin"));
  CHECK_THROWS_WITH(active::load_agent_config("", {"relocation.max_candidates=0"}), Catch::Contains("relocation.max_candidates"));
  CHECK_THROWS_WITH(active::load_agent_config("", {"relocation.margn=0.1"}), Catch::Contains("margn") && Catch::Contains("margin"));
  CHECK_THROWS_AS(active::load_agent_config("", {"relocation.=1"}), UsageError);
  CHECK_THROWS_WITH(active::load_agent_config("", {"relocation=3"}), Catch::Contains("relocation"));
}

TEST_CASE("a key of an earlier version fails with the name that replaced it", "[agent][config]") {
  CHECK_THROWS_WITH(active::load_agent_config("", {"map_relocation=false"}), Catch::Contains("map_relocation") && Catch::Contains("relocation.method"));
  CHECK_THROWS_WITH(active::load_agent_config("", {"w_allo_gain=0"}), Catch::Contains("w_map_gain"));
  CHECK_THROWS_WITH(active::load_agent_config("", {"stuck_gain=0"}), Catch::Contains("routes_below_gain"));
  CHECK_THROWS_WITH(active::load_agent_config("", {"max_doubt_steps=3"}), Catch::Contains("relocation.max_steps"));
}

TEST_CASE("goal colours are RGB triples on 0..255 with min <= max", "[agent][config]") {
  const active::AgentConfig c = active::load_agent_config("", {});
  CHECK(c.goal_colour_max == std::vector<int>{255, 255, 255});
  CHECK_THROWS_WITH(active::load_agent_config("", {"goal_colour_max=[275,275,275]"}), Catch::Contains("0..255"));
  CHECK_THROWS_WITH(active::load_agent_config("", {"goal_colour_min=[1,2]"}), Catch::Contains("goal_colour_min"));
  CHECK_THROWS_WITH(active::load_agent_config("", {"goal_colour_min=[250,250,250]", "goal_colour_max=[240,255,255]"}), Catch::Contains("goal_colour_min"));
}

TEST_CASE("each preset is the defaults with its own column, and its modes round-trip by name", "[agent][config]") {
  // paper is no diff on authors: it keeps haif's W2 and W3 weights where authors sets them to 0.
  const active::AgentConfig haif = active::AgentConfig::preset_named("haif"), authors = active::AgentConfig::preset_named("authors"),
                            paper = active::AgentConfig::preset_named("paper"), learned = active::AgentConfig::preset_named("learned");
  CHECK(authors.w_ego_gain == 0.0);
  CHECK(paper.w_ego_gain == haif.w_ego_gain);
  CHECK(paper.w_allo_preference == haif.w_allo_preference);
  CHECK(haif.to_json() == active::AgentConfig{}.to_json());
  // learned is haif with the learned cells and the authors' lookahead, nothing else.
  nlohmann::json learned_as_haif = learned.to_json();
  CHECK(learned_as_haif["cell_reader"] == "learned");
  CHECK(learned_as_haif["lookahead"] == authors.lookahead);
  CHECK(learned_as_haif["max_lookahead"] == authors.max_lookahead);
  for (const char* key : {"cell_reader", "lookahead", "max_lookahead"}) learned_as_haif.erase(key);
  nlohmann::json haif_rest = haif.to_json();
  haif_rest.erase("lookahead");
  haif_rest.erase("max_lookahead");
  learned_as_haif["preset"] = "haif";
  CHECK(learned_as_haif == haif_rest);
  CHECK_THROWS_WITH(active::load_agent_config("", {"preset=\"paper\"", "cell_reader=\"learned\""}), Catch::Contains("agent.cell_reader"));
  CHECK_THROWS_WITH(active::load_agent_config("", {"learned_cell_confidence=0.5"}), Catch::Contains("read only by cell_reader"));
  for (const active::AgentConfig& preset : {haif, authors, paper, learned}) {
    INFO(preset.preset);
    const nlohmann::json written = preset.to_json();
    CHECK(active::AgentConfig::from_json(written, "agent", active::AgentConfig{}).to_json() == written);
  }
  CHECK(paper.to_json()["place_boundary"] == "predicted_room");
  CHECK(authors.to_json()["relocation"]["method"] == "place_model");
  CHECK(haif.to_json()["fallbacks"] == nlohmann::json::array({"grow_lookahead", "least_recent_place", "ego_push"}));
  CHECK_THROWS_WITH(active::load_agent_config("", {"place_boundary=rooms"}), Catch::Contains("agent.place_boundary") && Catch::Contains("room_floor"));
}

TEST_CASE("every knob is written by to_json and documented in docs/AGENT.md", "[agent][config]") {
  // The knobs added after results were recorded are left out at their default, so that every
  // recorded config's episode keys stay as they were; set, they are written like the others.
  const nlohmann::json at_defaults = active::AgentConfig{}.to_json();
  for (const char* added : {"cell_reader", "learned_cell_confidence", "track_pose"}) {
    INFO(added);
    CHECK_FALSE(at_defaults.contains(added));
  }
  active::AgentConfig changed;
  changed.cell_reader = active::CellReader::Learned;
  changed.learned_cell_confidence = 0.5;
  changed.track_pose = false;
  const nlohmann::json written = changed.to_json();
  CHECK(written["cell_reader"] == "learned");
  CHECK(active::AgentConfig::from_json(written, "agent", active::AgentConfig{}).to_json() == written);
  const std::string doc = read_file(test::source_dir() + "/docs/AGENT.md");
  std::size_t count = 0;
  for (const std::string& key : active::AgentConfig::keys()) {
    INFO(key);
    const auto dot = key.find('.');
    CHECK((dot == std::string::npos ? written.contains(key) : written.at(key.substr(0, dot)).contains(key.substr(dot + 1))));
    CHECK(doc.find("`" + key + "`") != std::string::npos);
    ++count;
  }
  std::size_t leaves = 0;
  for (const auto& item : written.items()) leaves += item.value().is_object() ? item.value().size() : 1;
  CHECK(leaves == count);
}

TEST_CASE("an agent config file is read strictly and round-trips through to_json", "[agent][config]") {
  const std::string path = test::scratch_dir("agent_config") + "/config.json";
  write_file_atomic(path, R"({"agent": {"gamma": 3.5, "commit_steps": 2}})");
  const active::AgentConfig c = active::load_agent_config(path, {});
  CHECK(c.gamma == 3.5);
  CHECK(c.commit_steps == 2);
  const active::AgentConfig again = active::AgentConfig::from_json(c.to_json(), "agent", active::AgentConfig::preset_named("haif"));
  CHECK(again.to_json() == c.to_json());
  write_file_atomic(path, R"({"agent": {"gamma": "hot"}})");
  CHECK_THROWS_AS(active::load_agent_config(path, {}), ConfigError);
  write_file_atomic(path, R"({"agent": {}, "other": 1})");
  CHECK_THROWS_AS(active::load_agent_config(path, {}), ConfigError);
}

}  // namespace
}  // namespace haif
