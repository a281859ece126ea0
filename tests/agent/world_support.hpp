#pragma once
// Hand-made worlds for the agent's tests: a small maze drawn as text, the views it shows from a
// pose (every cell, no occlusion), and what an agent that explored it would remember.
#include <array>
#include <string>
#include <vector>

#include "haif/baselines/local_map.hpp"
#include "haif/env/observation.hpp"
#include "haif/env/view.hpp"
#include "relocation/map_matcher.hpp"

namespace haif::test {

using active::Colour;
using active::FloorColours;

// A small world drawn as text: '#' wall, 'r' red floor, 'b' blue floor, '.' black (corridor)
// floor, 'D' door; cells outside
// are walls. Views show every cell (no occlusion), which is all the matcher reads.
struct World {
  std::vector<std::string> rows;

  char at(int x, int y) const {
    if (y < 0 || y >= static_cast<int>(rows.size()) || x < 0 || x >= static_cast<int>(rows[static_cast<std::size_t>(y)].size())) return '#';
    return rows[static_cast<std::size_t>(y)][static_cast<std::size_t>(x)];
  }

  struct View {
    std::array<env::Object, 49> objects{};
    std::vector<std::uint8_t> rgb = std::vector<std::uint8_t>(env::kViewBytes, 0);
  };

  View view(const env::Pose& pose) const {
    View v;
    for (int i = 0; i < env::kViewTiles; ++i) {
      for (int j = 0; j < env::kViewTiles; ++j) {
        const env::Vec2 w = env::view_to_world(pose, i, j);
        const char c = at(w.x, w.y);
        env::Object o = c == '#' ? env::Object::Wall : c == 'D' ? env::Object::Door : env::Object::Floor;
        if (i == 3 && j == 6) o = env::Object::Empty;  // the agent's own cell
        v.objects[static_cast<std::size_t>(i * env::kViewTiles + j)] = o;
        const Colour colour = c == 'r' ? Colour{255, 76, 76} : c == 'b' ? Colour{76, 76, 255} : c == '.' ? Colour{76, 76, 76} : Colour{100, 100, 100};
        for (int py = 0; py < env::kTilePixels; ++py)
          for (int px = 0; px < env::kTilePixels; ++px)
            for (int k = 0; k < 3; ++k)
              v.rgb[static_cast<std::size_t>(((j * env::kTilePixels + py) * env::kViewPixels + i * env::kTilePixels + px) * 3 + k)] = colour[static_cast<std::size_t>(k)];
      }
    }
    return v;
  }
};

// Two rooms alike in every wall (the second is the first moved 8 cells east, far enough that no
// view from one shows the other), each with a door south into a corridor.
inline World two_rooms(char second_room, char first_corridor, char second_corridor) {
  World w{{
      "##############",
      "#rrrr####XXXX#",
      "#rrrr####XXXX#",
      "#rrrr####XXXX#",
      "##D#######D###",
      "##A#######B###",
      "##A#######B###",
      "##############",
  }};
  for (std::string& row : w.rows) {
    for (char& c : row) c = c == 'X' ? second_room : c == 'A' ? first_corridor : c == 'B' ? second_corridor : c;
  }
  return w;
}

// Two rooms joined by a corridor with a door in its middle, as the generated mazes join them.
inline World corridor_between_rooms() {
  return World{{
      "################",
      "#rrrr#####bbbb##",
      "#rrrr..D..bbbb##",
      "#rrrr#####bbbb##",
      "################",
  }};
}

struct Memory {
  baselines::LocalMap map;
  FloorColours colours;
  std::vector<env::Vec2> free_cells;

  void see(const World& world, const env::Pose& pose) {
    const World::View v = world.view(pose);
    map.integrate(v.objects, pose);
    for (int i = 0; i < env::kViewTiles; ++i) {
      for (int j = 0; j < env::kViewTiles; ++j) {
        const env::Object o = v.objects[static_cast<std::size_t>(i * env::kViewTiles + j)];
        if (o != env::Object::Floor && o != env::Object::Door) continue;
        const env::Vec2 w = env::view_to_world(pose, i, j);
        if (o == env::Object::Floor) colours[{w.x, w.y}] = active::tile_colour(v.rgb.data(), i, j);
        bool known = false;
        for (const env::Vec2& c : free_cells) known = known || (c.x == w.x && c.y == w.y);
        if (!known) free_cells.push_back(w);
      }
    }
  }
};

// What the agent saw while exploring: every cell of both rooms and their corridors.
inline Memory seen(const World& world) {
  Memory m;
  // A cell the agent stands on shows as itself only from elsewhere, hence two spots per room.
  for (int dir = 0; dir < 4; ++dir) {
    for (const env::Pose& p : {env::Pose{2, 2, dir}, env::Pose{3, 3, dir}, env::Pose{10, 2, dir}, env::Pose{11, 3, dir}}) m.see(world, p);
  }
  m.see(world, {2, 4, 1});
  m.see(world, {10, 4, 1});
  return m;
}

}  // namespace haif::test
