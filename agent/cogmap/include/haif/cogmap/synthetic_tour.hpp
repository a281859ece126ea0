#pragma once
// Synthetic input for tests and benchmarks of the map, without the environment: square rooms
// on a grid joined by straight corridors, walked cell by cell with quarter turns (one step per
// move or turn), as the MiniGrid agent moves. Inside a room the walker sees that room's
// descriptor and its pose in the room's frame; in corridors it sees nothing.
#include <cstdint>
#include <optional>
#include <vector>

#include "haif/cogmap/cognitive_map.hpp"

namespace haif::cogmap {

struct SyntheticRoom {
  int x0 = 0, y0 = 0;  // interior corner
  int size = 4;        // interior side
  bool contains(int x, int y) const { return x >= x0 && y >= y0 && x < x0 + size && y < y0 + size; }
};

struct TourStep {
  Pose2 odometry;  // exact, in the frame of the walker's start pose
  std::optional<PlaceObservation> place;
  int room = -1;              // the room the walker is in, -1 in a corridor
  int x = 0, y = 0, dir = 0;  // true cell and direction (0 east, 1 south, ...)
};

class SyntheticWalker {
 public:
  // `descriptors[r]` is room r's descriptor.
  SyntheticWalker(std::vector<SyntheticRoom> rooms, std::vector<std::vector<float>> descriptors, int x, int y, int dir);

  // Walks to (x, y): turns on the spot, then straight lines, x first then y (or y first).
  void walk_to(int x, int y, bool x_first = true);
  void turn(int quarter_turns);  // + right, - left
  void forward();
  void wait();  // a step without motion

  const std::vector<TourStep>& steps() const { return steps_; }

 private:
  void record();
  void face(int dir);

  std::vector<SyntheticRoom> rooms_;
  std::vector<std::vector<float>> descriptors_;
  int start_x_, start_y_, start_dir_;
  int x_, y_, dir_;
  std::vector<TourStep> steps_;
};

// rows x cols rooms of 4 cells, 5 cells apart (a corridor of 5 between two room interiors),
// visited `laps` times in a snake order, along the rows on even laps and along the columns on
// odd ones; random descriptors of `dimension` values drawn from `seed`.
std::vector<TourStep> snake_tour(int rows, int cols, int laps, int dimension, std::uint64_t seed);

}  // namespace haif::cogmap
