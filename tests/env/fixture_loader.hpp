#pragma once
// Reads the reference fixtures (../shared/fixtures/reference_env/FORMAT.md).
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "haif/core/image.hpp"
#include "haif/env/maze_config.hpp"
#include "haif/env/types.hpp"

namespace haif::test {

struct FixtureStep {
  int action = -1;  // -1 at t = 0
  env::Pose agent;
  int pose[3] = {0, 0, 0};
  int vel[2] = {0, 0};
  double reward = 0.0;
};

struct Fixture {
  std::string name;
  std::string directory;
  env::MazeConfig config;
  std::uint64_t seed = 0;
  int width = 0, height = 0, max_steps = 0;
  env::Pose start;
  std::string goal_colour;
  int goal_x = 0, goal_y = 0;
  std::vector<std::vector<env::Cell>> rows;  // [y][x]
  std::vector<FixtureStep> steps;
  ImageRGB frames;      // stacked 56-pixel frames
  ImageRGB final_full;  // full map at 8 px
};

// Every case in the folder, sorted by name; empty when the folder does not exist.
std::vector<std::string> fixture_names(const std::string& directory);
Fixture load_fixture(const std::string& directory, const std::string& name);

}  // namespace haif::test
