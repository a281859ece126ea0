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
  CHECK(c.fallbacks == std::vector<std::string>{"ego_push"});
  CHECK_THROWS_WITH(active::load_agent_config("", {"lookahed=5"}), Catch::Contains("lookahed"));
  CHECK_THROWS_AS(active::load_agent_config("", {"lookahead=0"}), ConfigError);
  CHECK_THROWS_AS(active::load_agent_config("", {"lookahead"}), UsageError);
  CHECK_THROWS_WITH(active::load_agent_config("", {"fallbacks=[\"panic\"]"}), Catch::Contains("panic"));
}

TEST_CASE("the authors preset is W1 (the model's information gain) only", "[agent][config]") {
  const active::AgentConfig a = active::load_agent_config("", {"preset=\"authors\""});
  CHECK(a.w_allo_model_gain == 1.0);
  CHECK(a.w_allo_gain == 0.0);
  CHECK(a.w_ego_gain == 0.0);
  CHECK(a.w_allo_preference == 0.0);
  CHECK(a.lookahead == 5);
  // A preset is a starting point: keys after it still apply.
  CHECK(active::load_agent_config("", {"preset=authors", "lookahead=3"}).lookahead == 3);
  CHECK_THROWS_WITH(active::load_agent_config("", {"preset=mine"}), Catch::Contains("preset"));
}

TEST_CASE("the relocation's map evidence is on for haif, off for the authors' preset, and checked", "[agent][config]") {
  const active::AgentConfig haif = active::load_agent_config("", {});
  CHECK(haif.map_colour);
  CHECK(haif.relocation_recheck > 0.0);
  const active::AgentConfig authors = active::load_agent_config("", {"preset=authors"});
  CHECK_FALSE(authors.map_colour);
  CHECK(authors.relocation_recheck == 0.0);
  CHECK(authors.doubt_poses_per_place == 3);
  CHECK(active::load_agent_config("", {"map_colour=false", "doubt_poses_per_place=2"}).doubt_poses_per_place == 2);
  CHECK_THROWS_WITH(active::load_agent_config("", {"relocation_recheck=1.5"}), Catch::Contains("relocation_recheck"));
  CHECK_THROWS_WITH(active::load_agent_config("", {"doubt_poses_per_place=0"}), Catch::Contains("doubt_poses_per_place"));
  // Relocation by the occupancy map is the haif agent's; the authors relocate by the place model.
  CHECK(haif.map_relocation);
  CHECK_FALSE(authors.map_relocation);
  CHECK(active::load_agent_config("", {"relocation_lookahead=3"}).relocation_lookahead == 3);
  CHECK_THROWS_WITH(active::load_agent_config("", {"relocation_lookahead=0"}), Catch::Contains("relocation_lookahead"));
  CHECK_THROWS_WITH(active::load_agent_config("", {"relocation_margin=-0.1"}), Catch::Contains("relocation_margin"));
  CHECK_THROWS_WITH(active::load_agent_config("", {"relocation_hypotheses=0"}), Catch::Contains("relocation_hypotheses"));
}

TEST_CASE("an agent config file is read strictly and round-trips through to_json", "[agent][config]") {
  const std::string path = test::scratch_dir("agent_config") + "/config.json";
  write_file_atomic(path, R"({"agent": {"gamma": 3.5, "commit_steps": 2}})");
  const active::AgentConfig c = active::load_agent_config(path, {});
  CHECK(c.gamma == 3.5);
  CHECK(c.commit_steps == 2);
  const active::AgentConfig again = active::AgentConfig::from_json(c.to_json(), "agent", active::AgentConfig{});
  CHECK(again.to_json() == c.to_json());
  write_file_atomic(path, R"({"agent": {"gamma": "hot"}})");
  CHECK_THROWS_AS(active::load_agent_config(path, {}), ConfigError);
  write_file_atomic(path, R"({"agent": {}, "other": 1})");
  CHECK_THROWS_AS(active::load_agent_config(path, {}), ConfigError);
}

}  // namespace
}  // namespace haif
