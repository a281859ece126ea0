// `haif map render MAP --out PNG`: places at their global poses, links, doors, the current
// place; with --over-maze and the maze flags, drawn over the maze the map was built in, so a
// reader sees whether they match. (Imagined rooms need a place belief per experience, which the
// agent will keep; maps built from the oracle tour have none.)
#include <cmath>
#include <cstdio>

#include "command_registry.hpp"
#include "haif/cogmap/cognitive_map.hpp"
#include "haif/cogmap/map_render.hpp"
#include "haif/core/image_io.hpp"
#include "haif/env/render.hpp"
#include "maze_options.hpp"

namespace haif::tools {
namespace cmd_map_render {

struct RenderOptions {
  std::string map;
  std::string out = "cogmap.png";
  int pixels_per_cell = 16;
  bool no_labels = false;
  bool over_maze = false;
  MazeOptions maze;
};

// The maze drawn without the agent, the map over it: map poses are odometry from the start pose
// (haif map build), so the map frame's origin is the maze's start.
ImageRGB render_over_maze(const cogmap::CognitiveMap& map, const RenderOptions& options, const cogmap::MapRenderStyle& style) {
  const env::Maze maze = options.maze.build();
  env::MapRenderOptions render;
  render.tile_size = options.pixels_per_cell;
  render.draw_agent = false;
  ImageRGB image = env::render_map(maze.grid, maze.start, render);
  const cogmap::Pose2 start = cogmap::grid_pose(maze.start.x, maze.start.y, maze.start.dir);
  cogmap::draw_cognitive_map_over(image, map, start, options.pixels_per_cell, style);
  return image;
}

void run_render(const RenderOptions& options) {
  const cogmap::CognitiveMap map = cogmap::CognitiveMap::load(options.map);
  cogmap::MapRenderStyle style;
  style.pixels_per_cell = options.pixels_per_cell;
  style.labels = !options.no_labels;
  const ImageRGB image = options.over_maze ? render_over_maze(map, options, style) : cogmap::render_cognitive_map(map, style);
  write_png(options.out, image);
  std::printf("map:    %s: %d places, %zu links, current place %d\n", options.map.c_str(), map.experiences().size(),
              map.experiences().links().size(), map.current());
  std::printf("image:  %s (%dx%d px)\n", options.out.c_str(), image.width, image.height);
}

void setup(CLI::App& app) {
  auto options = std::make_shared<RenderOptions>();
  app.add_option("map", options->map, "cognitive map file (haif map build --out)")->required();
  app.add_option("--out,-o", options->out, "PNG file to write")->capture_default_str();
  app.add_option("--pixels-per-cell", options->pixels_per_cell, "pixels per grid cell")
      ->capture_default_str()
      ->check(CLI::Range(2, 64));
  app.add_flag("--no-labels", options->no_labels, "leave the place ids out");
  app.add_flag("--over-maze", options->over_maze, "draw the map over its maze (the maze flags below, as given to haif map build)");
  add_maze_options(app, options->maze);
  app.callback([options] { run_render(*options); });
}

HAIF_REGISTER_COMMAND({{"map", "render"},
                       "Draw a cognitive map: places at their global poses, links, doors, current place",
                       setup});

}  // namespace cmd_map_render
}  // namespace haif::tools
