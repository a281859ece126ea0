// `haif map build`: a cognitive map from an oracle tour of a maze, fed ground-truth rooms as
// place descriptors (no neural model); saves the map and scores it against the maze.
#include <cstdio>
#include <nlohmann/json.hpp>

#include "haif/baselines/room_tour.hpp"
#include "command_registry.hpp"
#include "haif/cogmap/cognitive_map.hpp"
#include "haif/core/config.hpp"
#include "haif/core/error.hpp"
#include "maze_options.hpp"

namespace haif::tools {
namespace cmd_map_build {

struct BuildOptions {
  MazeOptions maze;
  std::string out;
  std::string cogmap_config;
  bool json = false;
};

cogmap::CognitiveMapConfig read_cogmap_config(const std::string& path) {
  if (path.empty()) return {};
  const auto json = load_json_file(path);
  ConfigReader top(json, path);
  ConfigReader section = top.child("cognitive_map");
  cogmap::CognitiveMapConfig config = cogmap::CognitiveMapConfig::from_json(section);
  top.finish();
  return config;
}

void run_build(const BuildOptions& options) {
  if (options.out.empty()) throw UsageError("--out MAP.json is required");
  const cogmap::CognitiveMapConfig config = read_cogmap_config(options.cogmap_config);
  env::Environment environment(options.maze.build(), env::RenderMode::SymbolicOnly);
  cogmap::CognitiveMap map(config);
  std::vector<int> room_of_experience;
  long long steps = 1;
  baselines::feed(map, environment, environment.reset(), room_of_experience);
  baselines::tour_corridors(environment, [&](const env::Observation& o) {
    baselines::feed(map, environment, o, room_of_experience);
    ++steps;
  });
  map.save(options.out);
  const baselines::TourScore s = baselines::score_tour(environment.maze(), map, room_of_experience);
  if (options.json) {
    const nlohmann::json result = {{"map", options.out},
                                   {"steps", steps},
                                   {"rooms", s.rooms},
                                   {"corridors", s.corridors},
                                   {"experiences", s.experiences},
                                   {"links", s.links},
                                   {"one_experience_per_room", s.one_experience_per_room},
                                   {"one_link_per_corridor", s.one_link_per_corridor}};
    std::printf("%s\n", result.dump().c_str());
    return;
  }
  std::printf("tour:        %lld steps through every corridor\n", steps);
  std::printf("experiences: %d for %d rooms (%s)\n", s.experiences, s.rooms,
              s.one_experience_per_room ? "one per room" : "NOT one per room");
  std::printf("links:       %d for %d corridors (%s)\n", s.links, s.corridors,
              s.one_link_per_corridor ? "one per corridor" : "NOT one per corridor");
  std::printf("map:         %s\n", options.out.c_str());
}

void setup(CLI::App& app) {
  auto options = std::make_shared<BuildOptions>();
  add_maze_options(app, options->maze);
  app.add_option("--out,-o", options->out, "cognitive map file to write (JSON)");
  app.add_option("--cogmap-config", options->cogmap_config, "JSON file whose \"cognitive_map\" section sets the map");
  app.add_flag("--json", options->json, "print one JSON object");
  app.callback([options] { run_build(*options); });
}

const bool kGroup = register_group("map", "Cognitive maps: build one from an oracle tour, draw one");
HAIF_REGISTER_COMMAND({{"map", "build"}, "Build a cognitive map from an oracle tour with ground-truth rooms as places", setup});

}  // namespace cmd_map_build
}  // namespace haif::tools
