// The shipped weights match their model cards and load.
#include <torch/torch.h>

#include <filesystem>
#include <vector>

#include <catch2/catch.hpp>

#include "haif/core/config.hpp"
#include "haif/core/hash.hpp"
#include "haif/models/checkpoint.hpp"
#include "test_support.hpp"

namespace {

// weights/NAME.pt against weights/NAME.json: the bytes, the evaluation measured on them, the
// headline figures repeated from it, the model config and step, no machine path, under 20 MB.
template <typename Model>
void check_shipped(const std::string& name, const std::vector<const char*>& headline) {
  const std::string weights = haif::test::source_dir() + "/weights/" + name + ".pt";
  const std::string card_path = haif::test::source_dir() + "/weights/" + name + ".json";
  REQUIRE(std::filesystem::exists(weights));
  const nlohmann::json card = haif::load_json_file(card_path);
  CHECK(haif::sha256_file_hex(weights) == card.at("sha256").get<std::string>());
  // The card's figures were measured on these very bytes (tools/reship_cards.sh re-measures them).
  CHECK(card.at("evaluation").at("checkpoint_sha256") == card.at("sha256"));
  CHECK(card.dump().find("\"/") == std::string::npos);  // no path of the machine that made it
  CHECK(std::filesystem::file_size(weights) < 20u * 1024u * 1024u);
  const auto checkpoint = haif::models::load_checkpoint<Model>(weights);
  CHECK(checkpoint.step == card.at("step").get<std::int64_t>());
  CHECK(checkpoint.model->config().to_json() == card.at("model"));
  CHECK_FALSE(checkpoint.has_optimizer);
  for (const char* key : headline) {
    INFO(key);
    CHECK(card.contains(key));
    CHECK(card[key] == card.at("evaluation").at(key));  // the headline is the evaluation's own figure
  }
  CHECK(card.at("evaluation").at("checkpoint_step") == card.at("step"));
}

}  // namespace

TEST_CASE("weights/ego.pt matches weights/ego.json and loads", "[models][weights]") {
  check_shipped<haif::models::EgocentricModel>("ego", {"collision_balanced_accuracy_1", "collision_balanced_accuracy_5", "mse_ratio_1", "mse_ratio_5"});
}

TEST_CASE("weights/allo.pt matches weights/allo.json and loads", "[models][weights]") {
  check_shipped<haif::models::AllocentricModel>("allo", {"mse_unvisited_after_3", "mse_unvisited_after_15", "views_to_plateau", "room_confusion_colour",
                                                         "room_confusion_shape", "room_confusion_white_tile"});
}

TEST_CASE("weights/view.pt matches weights/view.json and loads", "[models][weights]") {
  check_shipped<haif::models::ViewReaderModel>("view", {"accuracy_none", "shown_accuracy_none", "wall_read_open_none", "accuracy_moderate",
                                                        "shown_accuracy_moderate", "wall_read_open_moderate", "accuracy_severe",
                                                        "shown_accuracy_severe"});
}
