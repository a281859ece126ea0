#pragma once
// The vocabulary of the MiniGrid room mazes, with the reference's numeric indices (REFERENCE.md §1,
// fixtures FORMAT.md) so that encodings and files stay comparable with the authors' environment.
#include <cstdint>
#include <optional>
#include <string>

namespace haif::env {

enum class Object : std::uint8_t { Unseen = 0, Empty = 1, Wall = 2, Floor = 3, Door = 4, Key = 5, Ball = 6, Box = 7, Goal = 8, Lava = 9, Agent = 10 };
enum class Colour : std::uint8_t { Red = 0, Green = 1, Blue = 2, Purple = 3, Yellow = 4, Grey = 5, Black = 6, White = 7, WhiteFloor = 8 };
inline constexpr std::uint8_t kDoorOpen = 0;
inline constexpr std::uint8_t kDoorClosed = 1;

// One grid cell as the reference encodes it: (object, colour, state).
struct Cell {
  Object object = Object::Floor;
  Colour colour = Colour::Black;
  std::uint8_t state = 0;
  bool operator==(const Cell& o) const { return object == o.object && colour == o.colour && state == o.state; }
  bool operator!=(const Cell& o) const { return !(*this == o); }
};

inline constexpr Cell kWallCell{Object::Wall, Colour::Grey, 0};
inline constexpr Cell kBlackFloorCell{Object::Floor, Colour::Black, 0};
inline constexpr Cell kClosedDoorCell{Object::Door, Colour::White, kDoorClosed};
inline constexpr Cell kOpenDoorCell{Object::Door, Colour::White, kDoorOpen};
inline constexpr Cell kGoalCell{Object::Goal, Colour::White, 0};

// Dense index of a cell triple, used for lookup tables (passability, tiles).
using CellCode = std::uint16_t;
inline constexpr int kCellCodeCount = 11 * 9 * 3;
inline constexpr CellCode cell_code(Cell c) {
  return static_cast<CellCode>((static_cast<int>(c.object) * 9 + static_cast<int>(c.colour)) * 3 + c.state);
}
inline constexpr Cell cell_from_code(CellCode code) {
  return Cell{static_cast<Object>(code / 27), static_cast<Colour>((code / 3) % 9), static_cast<std::uint8_t>(code % 3)};
}

// The agent can stand on it (floors, goals, open doors).
bool is_passable(Cell cell);
// Light passes through it (everything but walls and closed doors).
bool is_transparent(Cell cell);

// Direction index: 0 = east (+x), 1 = south (+y), 2 = west, 3 = north. Right turn = +1.
struct Vec2 {
  int x = 0;
  int y = 0;
  bool operator==(const Vec2& o) const { return x == o.x && y == o.y; }
  bool operator!=(const Vec2& o) const { return !(*this == o); }
};
inline constexpr Vec2 kDirectionVectors[4] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
inline Vec2 direction_vector(int dir) { return kDirectionVectors[dir & 3]; }

// A pose on the grid: x = column, y = row, dir as above.
struct Pose {
  int x = 0;
  int y = 0;
  int dir = 0;
  bool operator==(const Pose& o) const { return x == o.x && y == o.y && dir == o.dir; }
  bool operator!=(const Pose& o) const { return !(*this == o); }
};

// The reference's action indices for 0..2; NoOp is ours (the reference's 'done' key toggles a
// door in front closed, which NoOp deliberately does not).
enum class Action : std::uint8_t { TurnLeft = 0, TurnRight = 1, Forward = 2, NoOp = 3 };
inline constexpr int kActionCount = 4;

const char* colour_name(Colour colour);
std::optional<Colour> parse_colour(const std::string& name);
const char* object_name(Object object);
const char* direction_name(int dir);  // "east", "south", "west", "north"
std::optional<int> parse_direction(const std::string& name);
const char* action_name(Action action);

}  // namespace haif::env
