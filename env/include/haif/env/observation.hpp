#pragma once
// What an agent receives each step. Nothing here reveals the true pose, room or map: evaluation
// code reads those from GroundTruth (ground_truth.hpp), which agents never get.
#include <array>
#include <cstdint>

#include "haif/env/types.hpp"

namespace haif::env {

inline constexpr int kViewTiles = 7;
inline constexpr int kTilePixels = 8;
inline constexpr int kViewPixels = kViewTiles * kTilePixels;  // 56
inline constexpr int kViewBytes = kViewPixels * kViewPixels * 3;
inline constexpr int kSymbolicBytes = kViewTiles * kViewTiles * 3;

// Odometry in the agent's own start frame: starts at (0, 0, 0) whatever the true heading;
// x points along the start heading, y to its right; heading counts right turns mod 4.
struct Odometry {
  int x = 0;
  int y = 0;
  int heading = 0;
  bool operator==(const Odometry& o) const { return x == o.x && y == o.y && heading == o.heading; }
};

// The reference's `vel_ob`: (1, 0) moved forward, (0, 1) turned right, (0, -1) turned left,
// (0, 0) blocked or no-op.
struct Motion {
  int forward = 0;
  int turn = 0;
  bool operator==(const Motion& o) const { return forward == o.forward && turn == o.turn; }
};

struct Observation {
  // 56x56 RGB, row-major, interleaved: byte-identical to the reference's RGBImgPartialObsWrapper.
  std::array<std::uint8_t, kViewBytes> rgb{};
  // The reference's obs['image'] before rendering: (object, colour, state) per view cell, in
  // numpy's C order of a (7, 7, 3) array indexed [i][j][k], i = view column, j = view row;
  // the agent is at i = 3, j = 6, looking towards j = 0.
  std::array<std::uint8_t, kSymbolicBytes> symbolic{};
  bool rgb_valid = false;  // false when the environment runs in symbolic-only mode
  Action action = Action::NoOp;  // commanded action of this step (NoOp after reset)
  bool collision = false;        // a forward was blocked
  Odometry odometry;
  Motion motion;
  double reward = 0.0;
  int step = 0;
  bool done = false;  // step budget of the config reached

  const std::uint8_t* symbolic_cell(int i, int j) const { return symbolic.data() + (i * kViewTiles + j) * 3; }
};

}  // namespace haif::env
