// Data collection: deterministic for any job count, resumable, strict about configs, and its
// shards read back exactly as written.
#include <torch/torch.h>

#include <filesystem>

#include <catch2/catch.hpp>

#include "haif/core/error.hpp"
#include "haif/core/files.hpp"
#include "haif/training/collector.hpp"
#include "haif/training/ego_dataset.hpp"
#include "test_support.hpp"

using namespace haif;
using namespace haif::training;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

CollectConfig small_config() {
  CollectConfig c;
  c.rooms_rows = 2;
  c.rooms_cols = 2;
  c.room_widths = {4, 5};
  c.mazes_per_width = 3;
  c.steps = 40;
  return c;
}

std::string fresh_dir(const std::string& name) { return test::scratch_path("collect/" + name); }

std::string shard_hashes(const std::string& dir) {
  std::string all;
  const nlohmann::json manifest = load_manifest(dir);  // a range-for over a temporary's member would read freed memory
  for (const auto& entry : manifest["shards"]) all += entry["sha256"].get<std::string>() + "\n";
  return all;
}

}  // namespace

TEST_CASE("the same config gives the same dataset for any job count", "[training][collect]") {
  const std::string one = fresh_dir("jobs1"), two = fresh_dir("jobs2");
  collect_dataset(small_config(), one, 1, false);
  collect_dataset(small_config(), two, 2, false);
  CHECK(shard_hashes(one) == shard_hashes(two));
  CHECK(read_file(one + "/manifest.json") == read_file(two + "/manifest.json"));
  const auto manifest = load_manifest(one);
  CHECK(manifest["shards"].size() == 6);
  CHECK(manifest["frames"] == 6 * 41);
  CHECK(manifest["held_out"] == false);
}

TEST_CASE("a shard reads back as the rollout that wrote it", "[training][collect]") {
  const CollectConfig config = small_config();
  const Sequence s = collect_sequence(config, plan_shard(config, 4));
  const std::vector<char> bytes = encode_shard(s);
  const Sequence back = decode_shard(bytes, "memory");
  CHECK(back.images == s.images);
  CHECK(back.actions == s.actions);
  CHECK(back.collisions == s.collisions);
  CHECK(back.odometry == s.odometry);
  CHECK(back.poses == s.poses);
  CHECK(back.rooms == s.rooms);
  CHECK(back.room_tiles == 5);
  CHECK(back.maze_seed == 1);
  CHECK(s.frames() == 41);
  CHECK(s.actions[0] == static_cast<std::uint8_t>(env::Action::NoOp));
  // Every collision is a forward that did not move the agent.
  for (int t = 1; t < s.frames(); ++t) {
    if (!s.collisions[static_cast<std::size_t>(t)]) continue;
    CHECK(s.actions[static_cast<std::size_t>(t)] == static_cast<std::uint8_t>(env::Action::Forward));
    CHECK(s.poses[static_cast<std::size_t>(3 * t)] == s.poses[static_cast<std::size_t>(3 * (t - 1))]);
  }
  CHECK_THROWS_AS(decode_shard(std::vector<char>(bytes.begin(), bytes.begin() + bytes.size() / 2), "half"), FormatError);
}

TEST_CASE("crafted shards that fuzzing found are refused with a format error", "[training][shard]") {
  const std::string dir = test::source_dir() + "/tests/fuzz/regressions/shard/";
  for (const char* name : {"memo_index_claims_gigabytes", "tensor_claims_more_than_its_storage", "pickle_length_claims_gigabytes",
                           "zip_read_past_end"}) {
    INFO(name);
    const std::string text = read_file(dir + name);
    CHECK_THROWS_AS(decode_shard(std::vector<char>(text.begin(), text.end()), name), FormatError);
  }
}

TEST_CASE("a killed collection resumes without duplicates or corrupt shards", "[training][collect]") {
  const std::string reference = fresh_dir("uninterrupted"), resumed = fresh_dir("resumed");
  collect_dataset(small_config(), reference, 2, false);
  collect_dataset(small_config(), resumed, 2, false);
  // What a kill leaves: a missing manifest, shards not yet written, a stray temporary file, a
  // shard whose hash file was not written yet.
  fs::remove(resumed + "/manifest.json");
  fs::remove(resumed + "/" + shard_file_name(2));
  fs::remove(resumed + "/" + shard_file_name(2) + ".sha256");
  fs::remove(resumed + "/" + shard_file_name(5) + ".sha256");
  write_file_atomic(resumed + "/" + shard_file_name(3) + ".tmp.999.0", "half a shard");
  const CollectResult result = collect_dataset(small_config(), resumed, 2, false);
  CHECK(result.shards_written == 1);
  CHECK(result.shards_skipped == 5);
  CHECK(read_file(resumed + "/manifest.json") == read_file(reference + "/manifest.json"));
  CHECK(SequenceDataset::load(resumed).sequences().size() == 6);
}

TEST_CASE("collection refuses another config in the same folder and bad configs", "[training][collect]") {
  const std::string dir = fresh_dir("other_config");
  collect_dataset(small_config(), dir, 1, false);
  CollectConfig other = small_config();
  other.steps = 41;
  CHECK_THROWS_WITH(collect_dataset(other, dir, 1, false), Contains("another config"));
  CHECK_THROWS_WITH(CollectConfig::from_json(nlohmann::json{{"step", 5}}), Contains("step"));
  CHECK_THROWS_WITH(CollectConfig::from_json(nlohmann::json{{"policies", {"random", "teleport"}}}), Contains("teleport"));
  CHECK_THROWS_WITH(CollectConfig::from_json(nlohmann::json{{"room_widths", {4, 13}}}), Contains("room_widths"));
  CHECK_THROWS_WITH(CollectConfig::from_json(nlohmann::json{{"first_maze_seed", 99990}}), Contains("held-out"));
  CHECK_NOTHROW(CollectConfig::from_json(nlohmann::json{{"first_maze_seed", 100000}}));
}

TEST_CASE("damaged datasets give a clear error naming the file", "[training][dataset]") {
  const std::string dir = fresh_dir("damaged");
  CHECK_THROWS_WITH(SequenceDataset::load(dir), Contains("manifest"));
  collect_dataset(small_config(), dir, 1, false);
  const std::string shard = dir + "/" + shard_file_name(1);
  std::string bytes = read_file(shard);
  bytes[bytes.size() / 2] ^= 0x55;
  write_file_atomic(shard, bytes);
  CHECK_THROWS_WITH(SequenceDataset::load(dir), Contains(shard_file_name(1)) && Contains("sha256"));
  write_file_atomic(shard, bytes.substr(0, 1000));
  CHECK_THROWS_WITH(SequenceDataset::load(dir, /*verify=*/false), Contains(shard_file_name(1)));
  write_file_atomic(dir + "/manifest.json", "{\"format\": \"something else\"}");
  CHECK_THROWS_WITH(SequenceDataset::load(dir), Contains("not a haif dataset manifest"));
}
