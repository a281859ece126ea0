#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "haif/core/files.hpp"
#include "haif/core/image_io.hpp"
#include "test_support.hpp"

using haif::test::haif_binary;
using haif::test::run_command;

namespace {

std::string temp_dir() {
  static const std::string dir = haif::test::scratch_dir("cogmap_cli");
  return dir;
}

}  // namespace

TEST_CASE("haif map build then haif map render draws the map", "[cogmap][cli]") {
  const std::string dir = temp_dir();
  const auto built = run_command(haif_binary() + " map build --rooms 4x5 --seed 3 --out " + dir + "/m.json --json");
  REQUIRE(built.exit_code == 0);
  const auto summary = nlohmann::json::parse(built.output);
  CHECK(summary["experiences"] == 20);
  CHECK(summary["links"] == summary["corridors"]);
  CHECK(summary["one_experience_per_room"] == true);
  CHECK(summary["one_link_per_corridor"] == true);
  // Deterministic: the same seed gives the same file, byte for byte.
  REQUIRE(run_command(haif_binary() + " map build --rooms 4x5 --seed 3 --out " + dir + "/m2.json").exit_code == 0);
  CHECK(haif::read_file(dir + "/m.json") == haif::read_file(dir + "/m2.json"));
  const auto drawn = run_command(haif_binary() + " map render " + dir + "/m.json --out " + dir + "/m.png");
  REQUIRE(drawn.exit_code == 0);
  CHECK_THAT(drawn.output, Catch::Contains("20 places, 31 links"));
  const haif::ImageRGB image = haif::read_png(dir + "/m.png");
  CHECK(image.width > 300);
  CHECK(image.height > 300);
}

TEST_CASE("haif map commands reject bad input with one line", "[cogmap][cli]") {
  const std::string dir = temp_dir();
  const auto missing = run_command(haif_binary() + " map render " + dir + "/nope.json --out " + dir + "/x.png");
  CHECK(missing.exit_code != 0);
  CHECK_THAT(missing.output, Catch::Contains("haif: error:") && Catch::Contains("nope.json"));
  haif::write_file_atomic(dir + "/cut.json", "{\"format\": \"haif-cognitive-map\", \"vers");
  const auto cut = run_command(haif_binary() + " map render " + dir + "/cut.json --out " + dir + "/x.png");
  CHECK(cut.exit_code != 0);
  CHECK_THAT(cut.output, Catch::Contains("truncated or corrupt"));
  CHECK_FALSE(std::filesystem::exists(dir + "/x.png"));
  const auto no_out = run_command(haif_binary() + " map build --rooms 4x5");
  CHECK(no_out.exit_code != 0);
  CHECK_THAT(no_out.output, Catch::Contains("--out"));
  haif::write_file_atomic(dir + "/c.json", "{\"cognitive_map\": {\"experiences\": {\"relax_lops\": 3}}}");
  const auto bad_config =
      run_command(haif_binary() + " map build --rooms 4x5 --cogmap-config " + dir + "/c.json --out " + dir + "/y.json");
  CHECK(bad_config.exit_code != 0);
  CHECK_THAT(bad_config.output, Catch::Contains("relax_lops"));
  CHECK_FALSE(std::filesystem::exists(dir + "/y.json"));
}

TEST_CASE("haif bench map --json prints the step cost and the bytes per place", "[cogmap][cli]") {
  const auto bench = run_command(haif_binary() + " bench map --json --laps 2");
  REQUIRE(bench.exit_code == 0);
  const auto result = nlohmann::json::parse(bench.output);
  CHECK(result["places"] == 100);
  CHECK(result["update_ms_100_places"].get<double>() > 0.0);
  CHECK(result["bytes_per_place"].get<double>() > 0.0);
}
