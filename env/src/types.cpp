#include "haif/env/types.hpp"

namespace haif::env {
namespace {
constexpr const char* kColourNames[] = {"red", "green", "blue", "purple", "yellow", "grey", "black", "white", "white_floor"};
constexpr const char* kObjectNames[] = {"unseen", "empty", "wall", "floor", "door", "key", "ball", "box", "goal", "lava", "agent"};
constexpr const char* kDirectionNames[] = {"east", "south", "west", "north"};
}  // namespace

bool is_passable(Cell cell) {
  switch (cell.object) {
    case Object::Empty:
    case Object::Floor:
    case Object::Goal:
      return true;
    case Object::Door:
      return cell.state == kDoorOpen;
    default:
      return false;
  }
}

bool is_transparent(Cell cell) {
  switch (cell.object) {
    case Object::Wall:
      return false;
    case Object::Door:
      return cell.state == kDoorOpen;
    default:
      return true;
  }
}

const char* colour_name(Colour colour) { return kColourNames[static_cast<int>(colour)]; }

std::optional<Colour> parse_colour(const std::string& name) {
  for (int i = 0; i < 9; ++i)
    if (name == kColourNames[i]) return static_cast<Colour>(i);
  return std::nullopt;
}

const char* object_name(Object object) { return kObjectNames[static_cast<int>(object)]; }

const char* direction_name(int dir) { return kDirectionNames[dir & 3]; }

std::optional<int> parse_direction(const std::string& name) {
  for (int i = 0; i < 4; ++i)
    if (name == kDirectionNames[i]) return i;
  return std::nullopt;
}

const char* action_name(Action action) {
  switch (action) {
    case Action::TurnLeft:
      return "left";
    case Action::TurnRight:
      return "right";
    case Action::Forward:
      return "forward";
    case Action::NoOp:
      return "noop";
  }
  return "?";
}

}  // namespace haif::env
