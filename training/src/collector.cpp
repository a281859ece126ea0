#include "haif/training/collector.hpp"

#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <thread>

#include "haif/core/error.hpp"
#include "haif/core/files.hpp"
#include "haif/core/hash.hpp"
#include "haif/core/output_lock.hpp"
#include "haif/core/progress.hpp"
#include "haif/core/stop.hpp"
#include "haif/env/maze.hpp"

namespace haif::training {
namespace fs = std::filesystem;

env::Pose draw_room_pose(const env::Maze& maze, Rng& rng) {
  if (maze.rooms.empty()) throw Error("maze " + std::to_string(maze.seed) + " has no rooms to start a place sequence in");
  const env::Room& room = maze.rooms[static_cast<std::size_t>(rng.uniform_int(0, static_cast<std::int64_t>(maze.rooms.size()) - 1))];
  return {static_cast<int>(rng.uniform_int(room.x0, room.x1)), static_cast<int>(rng.uniform_int(room.y0, room.y1)),
          static_cast<int>(rng.uniform_int(0, 3))};
}

Sequence collect_sequence(const CollectConfig& config, const ShardPlan& plan) {
  env::MazeConfig maze_config;
  maze_config.rooms_rows = config.rooms_rows;
  maze_config.rooms_cols = config.rooms_cols;
  maze_config.room_tiles = plan.room_tiles;
  maze_config.goal_rooms = config.goal_rooms;
  maze_config.max_steps = config.steps + 1;  // collection never ends on the reference's budget
  env::Environment environment(env::generate_maze(maze_config, plan.maze_seed));
  auto behaviour = make_behaviour(plan.policy, config.forward_probability);
  Rng rng(plan.behaviour_seed);

  Sequence s;
  s.room_tiles = plan.room_tiles;
  s.maze_seed = plan.maze_seed;
  s.policy = static_cast<int>(plan.policy);
  const std::size_t frames = static_cast<std::size_t>(config.steps) + 1;
  s.images.reserve(frames * env::kViewBytes);
  auto record = [&](const env::Observation& obs) {
    const env::GroundTruth& truth = environment.ground_truth();
    s.images.insert(s.images.end(), obs.rgb.begin(), obs.rgb.end());
    s.actions.push_back(static_cast<std::uint8_t>(obs.action));
    s.collisions.push_back(obs.collision ? 1 : 0);
    s.odometry.insert(s.odometry.end(), {static_cast<std::int16_t>(obs.odometry.x), static_cast<std::int16_t>(obs.odometry.y),
                                         static_cast<std::int16_t>(obs.odometry.heading)});
    s.poses.insert(s.poses.end(), {static_cast<std::int16_t>(truth.pose.x), static_cast<std::int16_t>(truth.pose.y),
                                   static_cast<std::int16_t>(truth.pose.dir)});
    s.rooms.push_back(static_cast<std::int16_t>(truth.room));
  };
  environment.reset();
  if (config.start == "room") environment.teleport(draw_room_pose(environment.maze(), rng));
  record(environment.observation());
  for (int t = 0; t < config.steps; ++t) record(environment.step(behaviour->next(environment, rng)));
  return s;
}

std::string shard_file_name(int index) {
  char name[32];
  std::snprintf(name, sizeof name, "shard-%05d.pt", index);
  return name;
}

namespace {

nlohmann::json shard_entry(const ShardPlan& plan, int frames, const std::string& sha256) {
  return {{"file", shard_file_name(plan.index)}, {"room_tiles", plan.room_tiles}, {"maze_seed", plan.maze_seed},
          {"policy", behaviour_name(plan.policy)}, {"frames", frames}, {"sha256", sha256}};
}

// Resuming: only the very same config may continue, or the shards would mix two datasets.
void check_or_write_config(const std::string& directory, const nlohmann::json& config_json) {
  const std::string config_path = directory + "/collect.json";
  if (fs::exists(config_path)) {
    nlohmann::json existing;
    try {
      existing = nlohmann::json::parse(read_file(config_path));
    } catch (const nlohmann::json::exception&) {
      throw FormatError(config_path + ": unreadable; remove the folder to start over");
    }
    if (existing != config_json) throw ConfigError(directory + " holds a dataset of another config; choose a new --out");
  } else {
    write_file_atomic(config_path, config_json.dump(2) + "\n");
  }
}

struct ShardOutcome {
  nlohmann::json entry;
  bool written = false;  // false: it was already complete
};

ShardOutcome collect_shard(const CollectConfig& config, const std::string& directory, int index) {
  const ShardPlan plan = plan_shard(config, index);
  const std::string path = directory + "/" + shard_file_name(index);
  const std::string hash_path = path + ".sha256";
  if (fs::exists(path)) {
    // A shard is renamed into place only when complete; its hash may be missing if the run
    // was killed between the two renames.
    std::string hash;
    if (fs::exists(hash_path)) {
      hash = read_file(hash_path);
    } else {
      hash = sha256_file_hex(path);
      write_file_atomic(hash_path, hash);
    }
    return {shard_entry(plan, config.steps + 1, hash), false};
  }
  const Sequence sequence = collect_sequence(config, plan);
  const std::vector<char> bytes = encode_shard(sequence);
  const std::string_view content(bytes.data(), bytes.size());
  const std::string hash = sha256_hex(content);
  write_file_atomic(path, content);
  write_file_atomic(hash_path, hash);
  return {shard_entry(plan, sequence.frames(), hash), true};
}

}  // namespace

CollectResult collect_dataset(const CollectConfig& config, const std::string& directory, int jobs, bool progress) {
  config.validate();
  if (jobs < 1) throw UsageError("--jobs must be >= 1");
  const OutputLock lock(directory);
  remove_stale_temporaries(directory, false);
  const auto start = std::chrono::steady_clock::now();
  const nlohmann::json config_json = config.to_json();
  check_or_write_config(directory, config_json);

  const int count = config.shard_count();
  std::vector<nlohmann::json> entries(static_cast<std::size_t>(count));
  std::atomic<int> next{0};
  std::atomic<int> written{0}, skipped{0};
  std::atomic<std::uint64_t> frames{0};
  ProgressBar bar("collect", static_cast<std::uint64_t>(count), progress);
  std::mutex error_mutex;
  std::string first_error;

  auto worker = [&] {
    for (int index = next++; index < count && !stop_requested(); index = next++) {
      try {
        ShardOutcome outcome = collect_shard(config, directory, index);
        entries[static_cast<std::size_t>(index)] = std::move(outcome.entry);
        ++(outcome.written ? written : skipped);
        frames += static_cast<std::uint64_t>(config.steps + 1);
        bar.advance();
      } catch (const std::exception& e) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (first_error.empty()) first_error = e.what();
        next = count;
      }
    }
  };
  std::vector<std::thread> threads;
  for (int j = 0; j < jobs; ++j) threads.emplace_back(worker);
  for (auto& thread : threads) thread.join();
  bar.finish();
  if (!first_error.empty()) throw Error(first_error);
  // Every shard on disk is complete; the manifest waits for the rest (a stop after the last
  // shard just finishes).
  if (written + skipped < count) throw_if_stop_requested(std::to_string(written + skipped) + " of " + std::to_string(count) + " shards in " + directory +
                          " (no manifest yet); rerun the same command to resume");

  nlohmann::json manifest = {{"format", kManifestFormat}, {"kind", "sequences"}, {"config", config_json},
                             {"held_out", config.held_out()}, {"shards", entries}, {"frames", frames.load()},
                             {"schema", "docs/DATASETS.md"}};
  write_file_atomic(directory + "/manifest.json", manifest.dump(1) + "\n");
  CollectResult result;
  result.shards_written = written;
  result.shards_skipped = skipped;
  result.frames = frames;
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

nlohmann::json load_manifest(const std::string& directory) {
  const std::string path = directory + "/manifest.json";
  if (!fs::exists(path)) throw FormatError(path + ": no manifest (not a dataset folder, or its collection did not finish)");
  nlohmann::json manifest;
  try {
    manifest = nlohmann::json::parse(read_file(path));
  } catch (const nlohmann::json::exception& e) {
    throw FormatError(path + ": not valid JSON (" + std::string(e.what()) + ")");
  }
  if (!manifest.is_object() || manifest.value("format", "") != kManifestFormat) {
    throw FormatError(path + ": not a haif dataset manifest (expected format '" + std::string(kManifestFormat) + "')");
  }
  if (!manifest.contains("shards") || !manifest["shards"].is_array()) throw FormatError(path + ": no shard list");
  return manifest;
}

}  // namespace haif::training
