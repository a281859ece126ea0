#include "haif/training/place_data.hpp"

#include <cstring>

#include "behaviour_knobs.hpp"
#include "haif/core/error.hpp"
#include "haif/core/knobs.hpp"
#include "haif/env/maze.hpp"
#include "haif/models/place_frame.hpp"
#include "haif/training/collector.hpp"

namespace haif::training {

PlaceBatch make_place_batch(const std::vector<const Sequence*>& sequences, const std::vector<int>& starts, int views) {
  const auto b = static_cast<int64_t>(sequences.size());
  torch::Tensor images = torch::empty({b, views, 56, 56, 3}, torch::kUInt8);
  torch::Tensor poses = torch::empty({b, views, 3}, torch::kLong);
  std::uint8_t* pixels = images.data_ptr<std::uint8_t>();
  int64_t* pose_out = poses.data_ptr<int64_t>();
  for (int64_t r = 0; r < b; ++r) {
    const Sequence& s = *sequences[static_cast<std::size_t>(r)];
    const int start = starts[static_cast<std::size_t>(r)];
    if (start < 0 || start + views > s.frames()) {
      throw Error("place sequence of " + std::to_string(s.frames()) + " frames has no " + std::to_string(views) + " views from " +
                  std::to_string(start));
    }
    std::memcpy(pixels + static_cast<std::size_t>(r * views) * env::kViewBytes, s.images.data() + static_cast<std::size_t>(start) * env::kViewBytes,
                static_cast<std::size_t>(views) * env::kViewBytes);
    auto world = [&](int t) {
      const std::size_t k = static_cast<std::size_t>(t) * 3;
      return env::Pose{s.poses[k], s.poses[k + 1], s.poses[k + 2]};
    };
    const env::Pose origin = world(start);
    for (int t = 0; t < views; ++t) {
      const env::Pose local = models::to_place_frame(origin, world(start + t));
      int64_t* out = pose_out + (r * views + t) * 3;
      out[0] = local.x;
      out[1] = local.y;
      out[2] = local.dir;
    }
  }
  return {images.to(torch::kFloat32).div_(255.0f).permute({0, 1, 4, 2, 3}).contiguous(), poses};
}

namespace {

// The field table of the generated place sequences (section "places"): every knob once. The maze
// knobs are checked as the collector config of each walk.
template <class Config, class Visit>
void for_each_place_stream_knob(Config& c, Visit&& visit) {
  visit("rooms_rows", c.rooms_rows, knobs::anything());
  visit("rooms_cols", c.rooms_cols, knobs::anything());
  visit("room_widths", c.room_widths, knobs::anything());
  visit("goal_rooms", c.goal_rooms, knobs::anything());
  visit("forward_probability", c.forward_probability, knobs::anything());
  visit("first_maze_seed", c.first_maze_seed, knobs::anything());  // below the held-out seeds with all mazes: below
  visit("mazes", c.mazes, knobs::at_least(1, "must be >= 1"));
  visit("validation_mazes", c.validation_mazes, knobs::at_least(1, "must be >= 1"));
  // Written only when it is not the one walk every earlier run had, so their records read the same.
  visit("walks", c.walks, knobs::omitted_at_default(knobs::anything()));
}

}  // namespace

void PlaceStreamConfig::validate() const {
  require_config(!walks.empty(), "places.walks", "needs at least one walk (room_walk, place_walk)");
  for (const BehaviourKind walk : walks) {
    require_config(walk == BehaviourKind::RoomWalk || walk == BehaviourKind::PlaceWalk, "places.walks",
                   std::string("a place sequence is walked by room_walk or place_walk, not ") + behaviour_name(walk));
    collect_config(2, walk).validate();
  }
  for_each_place_stream_knob(*this, BehaviourKnobChecker{knobs::Checker{"places."}});
  const std::uint64_t last = first_maze_seed + static_cast<std::uint64_t>(mazes) + static_cast<std::uint64_t>(validation_mazes);
  require_config(last <= 100000, "places.first_maze_seed", "training and validation mazes must stay below the held-out seeds (100000)");
}

PlaceStreamConfig PlaceStreamConfig::from_json(const nlohmann::json& object, const std::string& where) {
  PlaceStreamConfig c;
  ConfigReader top(object, where);
  knobs::Reader reader(top);
  for_each_place_stream_knob(c, BehaviourKnobReader(reader, "walk", "room_walk, place_walk"));
  reader.finish();
  c.validate();
  return c;
}

nlohmann::json PlaceStreamConfig::to_json() const {
  const PlaceStreamConfig default_config;
  nlohmann::json defaults = nlohmann::json::object();
  for_each_place_stream_knob(default_config, BehaviourKnobWriter{knobs::Writer{defaults}});
  nlohmann::json out = nlohmann::json::object();
  for_each_place_stream_knob(*this, BehaviourKnobWriter{knobs::Writer{out, &defaults}});
  return out;
}

CollectConfig PlaceStreamConfig::collect_config(int views, BehaviourKind walk) const {
  CollectConfig c;
  c.rooms_rows = rooms_rows;
  c.rooms_cols = rooms_cols;
  c.room_widths = room_widths;
  c.goal_rooms = goal_rooms;
  c.forward_probability = forward_probability;
  c.steps = views - 1;
  c.start = walk == BehaviourKind::PlaceWalk ? "door" : "room";
  c.policies = {walk};
  c.mazes_per_width = 1;
  return c;
}

PlaceStream::PlaceStream(PlaceStreamConfig config, int views, bool validation)
    : config_(std::move(config)), views_(views), validation_(validation) {
  for (const BehaviourKind walk : config_.walks) collect_.push_back(config_.collect_config(views, walk));
}

Sequence PlaceStream::sequence(std::uint64_t seed, std::uint64_t index) const {
  Rng rng(derive_seed(seed, index));
  ShardPlan plan;
  plan.room_tiles = config_.room_widths[static_cast<std::size_t>(rng.uniform_int(0, static_cast<std::int64_t>(config_.room_widths.size()) - 1))];
  const std::uint64_t first = config_.first_maze_seed + (validation_ ? static_cast<std::uint64_t>(config_.mazes) : 0);
  const int count = validation_ ? config_.validation_mazes : config_.mazes;
  plan.maze_seed = first + static_cast<std::uint64_t>(rng.uniform_int(0, count - 1));
  const std::size_t walk = config_.walks.size() == 1 ? 0 : static_cast<std::size_t>(rng.uniform_int(0, static_cast<std::int64_t>(config_.walks.size()) - 1));
  plan.policy = config_.walks[walk];
  plan.behaviour_seed = rng.next_u64();
  return collect_sequence(collect_[walk], plan);
}

PlaceBatch PlaceStream::batch(std::uint64_t seed, std::uint64_t first_index, int rows) const {
  std::vector<Sequence> sequences;
  sequences.reserve(static_cast<std::size_t>(rows));
  for (int r = 0; r < rows; ++r) sequences.push_back(sequence(seed, first_index + static_cast<std::uint64_t>(r)));
  std::vector<const Sequence*> pointers;
  for (const auto& s : sequences) pointers.push_back(&s);
  return make_place_batch(pointers, std::vector<int>(static_cast<std::size_t>(rows), 0), views_);
}

}  // namespace haif::training
