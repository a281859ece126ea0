// The egocentric model: shapes, gradients, checkpoints and the imagination API.
#include <torch/torch.h>

#include <catch2/catch.hpp>

#include "haif/core/error.hpp"
#include "haif/core/files.hpp"
#include "haif/models/checkpoint.hpp"
#include "haif/models/ego_imagination.hpp"
#include "haif/models/egocentric_model.hpp"
#include "test_support.hpp"

using namespace haif;
using namespace haif::models;
using Catch::Matchers::Contains;

namespace {

EgoModelConfig tiny_config(const std::string& architecture) {
  EgoModelConfig c;
  c.architecture = architecture;
  c.channels = architecture == "tile" ? std::vector<int>{8, 4} : std::vector<int>{4, 4, 4};
  c.latent = 8;
  c.lstm_hidden = 16;
  c.posterior_hidden = 16;
  c.decoder_hidden = 16;
  c.image_output = "sigmoid";
  c.collision_output = "sigmoid";
  return c;
}

std::string ego_scratch(const std::string& name) {
  static const std::string dir = test::scratch_dir("models");
  return dir + "/" + name;
}

}  // namespace

TEST_CASE("both architectures give the documented shapes and train every parameter", "[models][ego]") {
  for (const std::string architecture : {"reference", "tile"}) {
    INFO(architecture);
    torch::manual_seed(0);
    EgocentricModel model(tiny_config(architecture));
    const torch::Tensor images = torch::rand({2, 5, 3, 56, 56});
    const torch::Tensor actions = torch::zeros({2, 5, 3}).index_fill_(2, torch::tensor({0}), 1.0);
    const auto out = model->observe(actions, images);
    CHECK(out.images.sizes() == torch::IntArrayRef({2, 5, 3, 56, 56}));
    CHECK(out.collision_logits.sizes() == torch::IntArrayRef({2, 5}));
    CHECK(out.prior.mean.sizes() == torch::IntArrayRef({2, 5, 8}));
    CHECK(out.final_state.h.sizes() == torch::IntArrayRef({2, 16}));
    const auto rollout = model->imagine(out.final_state, actions, true);
    CHECK(rollout.images.sizes() == torch::IntArrayRef({2, 5, 3, 56, 56}));
    ego_loss(model, out, images, torch::zeros({2, 5}), {}).total.backward();
    for (const auto& p : model->named_parameters()) {
      INFO(p.key());
      REQUIRE(p.value().grad().defined());
      CHECK(p.value().grad().abs().sum().item<double>() > 0.0);
    }
  }
  CHECK_THROWS_AS(EgocentricModel(tiny_config("tile"))->observe(torch::zeros({2, 5, 3}), torch::zeros({2, 4, 3, 56, 56})), Error);
}

TEST_CASE("a checkpoint round trip gives identical outputs", "[models][ego][checkpoint]") {
  torch::manual_seed(1);
  EgocentricModel model(tiny_config("tile"));
  const std::string path = ego_scratch("round_trip.pt");
  save_checkpoint(path, model, nullptr, 42, {{"note", "test"}});
  EgoCheckpoint loaded = load_checkpoint<models::EgocentricModel>(path);
  CHECK(loaded.step == 42);
  CHECK(loaded.run["note"] == "test");
  CHECK_FALSE(loaded.has_optimizer);
  CHECK(loaded.model->config().to_json() == model->config().to_json());
  torch::NoGradGuard no_grad;
  const torch::Tensor images = torch::rand({1, 4, 3, 56, 56});
  const torch::Tensor actions = torch::zeros({1, 4, 3});
  const auto a = model->observe(actions, images);
  const auto b = loaded.model->observe(actions, images);
  CHECK(torch::equal(model->imagine(a.final_state, actions, true).images, loaded.model->imagine(a.final_state, actions, true).images));
  CHECK(torch::equal(model->decode_image(a.posterior.mean.select(1, 0)), loaded.model->decode_image(a.posterior.mean.select(1, 0))));
}

TEST_CASE("missing, truncated and foreign checkpoints give a clear error", "[models][ego][checkpoint]") {
  CHECK_THROWS_WITH(load_checkpoint<models::EgocentricModel>(ego_scratch("no_such.pt")), Contains("no_such.pt"));
  torch::manual_seed(2);
  EgocentricModel model(tiny_config("tile"));
  const std::string good = ego_scratch("good.pt");
  save_checkpoint(good, model, nullptr, 1, nlohmann::json::object());
  const std::string bytes = read_file(good);
  write_file_atomic(ego_scratch("truncated.pt"), bytes.substr(0, bytes.size() / 2));
  CHECK_THROWS_AS(load_checkpoint<models::EgocentricModel>(ego_scratch("truncated.pt")), FormatError);
  CHECK_THROWS_WITH(load_checkpoint<models::EgocentricModel>(ego_scratch("truncated.pt")), Contains("truncated.pt"));
  write_file_atomic(ego_scratch("text.pt"), "this is not a checkpoint\n");
  CHECK_THROWS_AS(load_checkpoint<models::EgocentricModel>(ego_scratch("text.pt")), FormatError);
  // A LibTorch archive of another kind.
  torch::serialize::OutputArchive other;
  other.write("haif_kind", c10::IValue(std::string("haif.allocentric_checkpoint.v1")));
  other.save_to(ego_scratch("other_kind.pt"));
  CHECK_THROWS_WITH(load_checkpoint<models::EgocentricModel>(ego_scratch("other_kind.pt")), Contains("not an egocentric-model checkpoint"));
}

TEST_CASE("imagination handles a batch of policies of different lengths", "[models][ego][imagination]") {
  torch::manual_seed(3);
  auto model = std::make_shared<EgocentricModelImpl>(tiny_config("tile"));
  EgoImaginer imaginer(model, 5, 7);
  std::vector<std::uint8_t> view(56 * 56 * 3, 80);
  CHECK(std::isfinite(imaginer.digest(env::Action::NoOp, view.data())));
  const std::vector<std::vector<env::Action>> policies = {
      {env::Action::Forward, env::Action::Forward, env::Action::TurnLeft}, {env::Action::TurnRight}, {}};
  const Imagination out = imaginer.imagine(policies, true);
  CHECK(out.policies == 3);
  CHECK(out.steps == 3);
  CHECK(out.samples == 5);
  CHECK(out.views.size() == 3u * 3u * 56u * 56u * 3u);
  for (float p : out.collision_probability) CHECK((p >= 0.0f && p <= 1.0f));
  CHECK(out.collision(1, 1) == 0.0f);  // past the end of a one-step policy
  CHECK(out.first_collision(2, 0, 0.5f) == 0);
  CHECK(out.info_gain[0] >= 0.0f);
  // Without views, the same seed gives the same collisions: the views are extra work, not extra randomness.
  EgoImaginer again(model, 5, 7);
  again.digest(env::Action::NoOp, view.data());
  CHECK(again.imagine(policies, false).collision_probability == out.collision_probability);
}
