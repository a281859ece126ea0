// The map in real 4x5 mazes, fed ground-truth rooms along an oracle tour (no neural model).
#include <catch2/catch.hpp>
#include <cstdio>

#include "haif/env/maze.hpp"
#include "haif/baselines/room_tour.hpp"

using namespace haif;

TEST_CASE("an oracle tour of 20 mazes of 4x5 rooms gives one experience per room and one link per corridor",
          "[cogmap][integration]") {
  env::MazeConfig config;
  config.rooms_rows = 4;
  config.rooms_cols = 5;
  int exact = 0;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    env::Environment environment(env::generate_maze(config, seed), env::RenderMode::SymbolicOnly);
    cogmap::CognitiveMap map;
    std::vector<int> rooms_of;
    const env::Observation& first = environment.reset();
    baselines::feed(map, environment, first, rooms_of);
    baselines::tour_corridors(environment, [&](const env::Observation& o) { baselines::feed(map, environment, o, rooms_of); });
    const baselines::TourScore s = baselines::score_tour(environment.maze(), map, rooms_of);
    INFO("seed " << seed << ": " << s.experiences << " experiences for " << s.rooms << " rooms, " << s.links << " links for "
                 << s.corridors << " corridors");
    CHECK(s.one_experience_per_room);
    CHECK(s.one_link_per_corridor);
    exact += s.exact() ? 1 : 0;
  }
  std::printf("oracle tour, 4x5 rooms, seeds 0..19: %d / 20 maps exact (one experience per room, one link per corridor)\n",
              exact);
  CHECK(exact == 20);
}

TEST_CASE("after a teleport the map re-localises within the first room entered", "[cogmap][integration]") {
  env::MazeConfig config;
  config.rooms_rows = 4;
  config.rooms_cols = 5;
  int relocalised_mazes = 0;
  for (std::uint64_t seed = 0; seed < 5; ++seed) {
    env::Environment environment(env::generate_maze(config, seed), env::RenderMode::SymbolicOnly);
    const env::Maze& maze = environment.maze();
    cogmap::CognitiveMap map;
    std::vector<int> rooms_of;
    baselines::feed(map, environment, environment.reset(), rooms_of);
    baselines::tour_corridors(environment, [&](const env::Observation& o) { baselines::feed(map, environment, o, rooms_of); });
    REQUIRE(map.experiences().size() == 20);
    // Into the room farthest from the agent, facing another way; odometry carries on.
    const env::Pose before = environment.ground_truth().pose;
    const env::Room* target = &maze.rooms[0];
    for (const env::Room& r : maze.rooms) {
      if (std::abs(r.x0 - before.x) + std::abs(r.y0 - before.y) >
          std::abs(target->x0 - before.x) + std::abs(target->y0 - before.y))
        target = &r;
    }
    environment.teleport({target->x0 + 1, target->y0 + 2, (before.dir + 1) & 3});
    bool relocalised = false;
    int steps_in_first_room = 0;
    auto on_step = [&](const env::Observation& o) {
      const cogmap::StepResult r = baselines::feed(map, environment, o, rooms_of);
      const int room = environment.ground_truth().room;
      if (!relocalised && room == target->id) ++steps_in_first_room;
      if (r.has(cogmap::kRelocalised)) {
        relocalised = true;
        CHECK(room == target->id);
      }
      if (relocalised && room >= 0) CHECK(rooms_of[static_cast<std::size_t>(map.current())] == room);
    };
    on_step(environment.step(env::Action::TurnLeft));
    // Then on through two more corridors: the map must stay where it jumped.
    int walked = 0;
    for (const env::Door& d : maze.doors) {
      if (walked == 2 || (d.room_a != environment.ground_truth().room && d.room_b != environment.ground_truth().room)) continue;
      const int next = d.room_a == environment.ground_truth().room ? d.room_b : d.room_a;
      baselines::walk(environment,
                   baselines::shortest_path(maze, {environment.ground_truth().pose.x, environment.ground_truth().pose.y},
                                         [&](env::Vec2 c) { return maze.room_at(c.x, c.y) == next; }),
                   on_step);
      ++walked;
    }
    INFO("seed " << seed);
    CHECK(relocalised);
    CHECK(steps_in_first_room == 1);
    CHECK(map.experiences().size() == 20);
    CHECK(baselines::score_tour(maze, map, rooms_of).exact());
    relocalised_mazes += relocalised ? 1 : 0;
  }
  std::printf("teleport, 4x5 rooms, seeds 0..4: re-localised in the first room in %d / 5\n", relocalised_mazes);
}
