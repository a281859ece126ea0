#include "fixture_loader.hpp"

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "haif/core/config.hpp"
#include "haif/core/image_io.hpp"

namespace haif::test {

std::vector<std::string> fixture_names(const std::string& directory) {
  std::vector<std::string> names;
  if (!std::filesystem::is_directory(directory)) return names;
  for (const auto& entry : std::filesystem::directory_iterator(directory)) {
    const auto path = entry.path();
    if (path.extension() == ".json") names.push_back(path.stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

Fixture load_fixture(const std::string& directory, const std::string& name) {
  const auto json = load_json_file(directory + "/" + name + ".json");
  Fixture f;
  f.name = name;
  f.directory = directory;
  f.config.room_tiles = json.at("room_interior_tiles").get<int>();
  f.config.rooms_rows = json.at("rooms_in_row").get<int>();
  f.config.rooms_cols = json.at("rooms_in_col").get<int>();
  f.config.max_steps = json.at("max_steps").get<int>();
  f.seed = json.at("seed").get<std::uint64_t>();
  f.width = json.at("width").get<int>();
  f.height = json.at("height").get<int>();
  f.max_steps = f.config.max_steps;
  const auto start = json.at("agent_start");
  f.start = {start[0].get<int>(), start[1].get<int>(), start[2].get<int>()};
  const auto goal = json.at("goal");
  f.goal_colour = goal[0].get<std::string>();
  f.goal_x = goal[1].get<int>();
  f.goal_y = goal[2].get<int>();
  for (const auto& row : json.at("grid_rows")) {
    std::vector<env::Cell> cells;
    std::istringstream in(row.get<std::string>());
    std::string triple;
    while (in >> triple) {
      int o, c, s;
      char comma;
      std::istringstream t(triple);
      t >> o >> comma >> c >> comma >> s;
      cells.push_back(env::Cell{static_cast<env::Object>(o), static_cast<env::Colour>(c), static_cast<std::uint8_t>(s)});
    }
    f.rows.push_back(cells);
  }
  for (const auto& step : json.at("steps")) {
    FixtureStep s;
    s.action = step.at("action").is_null() ? -1 : step.at("action").get<int>();
    const auto agent = step.at("agent");
    s.agent = {agent[0].get<int>(), agent[1].get<int>(), agent[2].get<int>()};
    for (int k = 0; k < 3; ++k) s.pose[k] = step.at("pose")[k].get<int>();
    for (int k = 0; k < 2; ++k) s.vel[k] = step.at("vel_ob")[k].get<int>();
    if (step.contains("reward")) s.reward = step.at("reward").get<double>();
    f.steps.push_back(s);
  }
  f.frames = read_png(directory + "/" + name + ".frames.png");
  f.final_full = read_png(directory + "/" + name + ".final_full.png");
  return f;
}

}  // namespace haif::test
