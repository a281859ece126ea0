// `haif render`: a maze to PNG, from a config and a seed or from a map file, with a summary.
#include <cstdio>

#include "command_registry.hpp"
#include "haif/core/config.hpp"
#include "haif/core/error.hpp"
#include "haif/core/image_io.hpp"
#include "haif/env/coverage.hpp"
#include "haif/env/environment.hpp"
#include "haif/env/map_file.hpp"
#include "haif/env/render.hpp"
#include "maze_options.hpp"

namespace haif::tools {
namespace cmd_render {

struct RenderOptions {
  MazeOptions maze;
  std::string out = "maze.png";
  int tile_size = 16;
  bool view = false;
  std::string save_map_path;
};

void run_render(const RenderOptions& options) {
  const env::Maze maze = options.maze.build();
  env::Environment environment(maze);
  const env::ObservableCells observable(maze);
  env::MapRenderOptions render;
  render.tile_size = options.tile_size;
  write_png(options.out, env::render_map(environment.current_grid(), maze.start, render));
  if (options.view) {
    ImageRGB view(env::kViewPixels, env::kViewPixels);
    std::copy(environment.observation().rgb.begin(), environment.observation().rgb.end(), view.pixels.begin());
    const std::string view_path = options.out.substr(0, options.out.rfind('.')) + ".view.png";
    write_png(view_path, upscale(view, 4));
    std::printf("view:      %s (the agent's first 56x56 observation, 4x)\n", view_path.c_str());
  }
  if (!options.save_map_path.empty()) env::save_map(maze, options.save_map_path);
  std::printf("%s", describe_maze(maze, observable).c_str());
  std::printf("image:     %s (%dx%d px)\n", options.out.c_str(), maze.grid.width() * options.tile_size, maze.grid.height() * options.tile_size);
}

void setup(CLI::App& app) {
  auto options = std::make_shared<RenderOptions>();
  add_maze_options(app, options->maze);
  app.add_option("--out,-o", options->out, "PNG file to write")->capture_default_str();
  app.add_option("--tile-size", options->tile_size, "pixels per grid cell")->capture_default_str()->check(CLI::Range(1, 64));
  app.add_flag("--view", options->view, "also write the agent's first egocentric view beside the PNG");
  app.add_option("--save-map", options->save_map_path, "also save the maze in the text map format");
  app.callback([options] { run_render(*options); });
}

HAIF_REGISTER_COMMAND({{"render"}, "Render a maze (from --rooms/--seed, --config or --map) to PNG and print its summary", setup});

}  // namespace cmd_render
}  // namespace haif::tools
