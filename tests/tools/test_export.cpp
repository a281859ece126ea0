// `haif export`: a model card is bound to the bytes beside it and to an evaluation of exactly
// those bytes, and carries no path of the machine that made it.
#include <filesystem>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "haif/core/config.hpp"
#include "haif/core/files.hpp"
#include "haif/core/hash.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using haif::test::run_command;

namespace {

struct ExportFixture {
  std::string dir = haif::test::scratch_dir("export");
  std::string final_pt = dir + "/run/final.pt";
  std::string eval = dir + "/eval.json";
  std::string out = dir + "/out/ego.pt";
  long long step = 0;
  ExportFixture() {
    fs::create_directories(dir + "/run");
    fs::create_directories(dir + "/out");
    fs::copy_file(haif::test::source_dir() + "/weights/ego.pt", final_pt);
    step = haif::load_json_file(haif::test::source_dir() + "/weights/ego.json").at("step").get<long long>();
  }
  void write_eval(const std::string& sha256, long long evaluated_step) const {
    const nlohmann::json m = {{"collision_balanced_accuracy_1", 1.0}, {"collision_balanced_accuracy_5", nullptr}, {"mse_ratio_1", 0.25},
                              {"mse_ratio_5", 0.5}, {"checkpoint", fs::absolute(final_pt).string()}, {"checkpoint_step", evaluated_step},
                              {"checkpoint_sha256", sha256}, {"data", "/somewhere/else/ego-heldout"}};
    haif::write_file_atomic(eval, m.dump());
  }
  haif::test::CommandResult export_ego() const {
    return run_command(haif::test::haif_binary() + " export ego --run " + dir + "/run --eval " + eval + " --out " + out);
  }
};

}  // namespace

TEST_CASE("haif export refuses an evaluation of other bytes or another step, writing nothing", "[tools][export]") {
  const ExportFixture f;
  const std::string right = haif::sha256_file_hex(f.final_pt);
  const std::string other = haif::sha256_file_hex(haif::test::source_dir() + "/weights/allo.pt");
  for (const auto& [sha256, step] : {std::make_pair(other, f.step), std::make_pair(right, f.step + 1), std::make_pair(std::string(), f.step)}) {
    INFO("evaluated sha256 '" << sha256 << "' step " << step);
    f.write_eval(sha256, step);
    const auto r = f.export_ego();
    CHECK(r.exit_code != 0);
    CHECK(r.output.rfind("haif: error: the evaluation measured", 0) == 0);
    CHECK(std::count(r.output.begin(), r.output.end(), '\n') == 1);
    CHECK_FALSE(fs::exists(f.out));
    CHECK_FALSE(fs::exists(f.dir + "/out/ego.json"));
  }
}

TEST_CASE("haif export binds the card to the bytes it measured and writes no absolute path", "[tools][export]") {
  const ExportFixture f;
  const std::string sha256 = haif::sha256_file_hex(f.final_pt);
  f.write_eval(sha256, f.step);
  const auto r = f.export_ego();
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  const nlohmann::json card = haif::load_json_file(f.dir + "/out/ego.json");
  CHECK(haif::sha256_file_hex(f.out) == sha256);
  CHECK(card["sha256"] == sha256);
  CHECK(card["evaluation"]["checkpoint_sha256"] == sha256);
  CHECK(card["step"] == f.step);
  for (const char* key : {"collision_balanced_accuracy_1", "collision_balanced_accuracy_5", "mse_ratio_1", "mse_ratio_5"}) {
    CHECK(card[key] == card["evaluation"][key]);
  }
  CHECK(card["collision_balanced_accuracy_5"].is_null());  // an empty denominator stays null on the card
  // Inside the working directory (the repository) a path is relative; outside it, a name.
  CHECK(card["evaluation"]["checkpoint"] == fs::path(f.final_pt).lexically_relative(haif::test::source_dir()).generic_string());
  CHECK(card["evaluation"]["data"] == "ego-heldout");
  CHECK(card.dump().find("\"/") == std::string::npos);
  CHECK(card["exported_by"].get<std::string>().rfind("haif export ego --run ", 0) == 0);
}
