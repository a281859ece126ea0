// The allocentric model: its view geometry agrees with the environment's, fusion is the product
// of Gaussians with the configured variance floor, shapes and gradients hold, checkpoints round
// trip and bad ones fail clearly, and the Place API keeps its promises (copies are independent,
// beliefs save and load exactly, best matches come sorted).
#include <torch/torch.h>

#include <filesystem>
#include <fstream>

#include <catch2/catch.hpp>

#include "haif/core/error.hpp"
#include "haif/env/environment.hpp"
#include "haif/env/maze.hpp"
#include "haif/env/view.hpp"
#include "haif/models/checkpoint.hpp"
#include "haif/models/checkpoint.hpp"
#include "haif/models/place_frame.hpp"
#include "haif/models/place_model.hpp"
#include "learning_support.hpp"
#include "test_support.hpp"

using namespace haif;
using namespace haif::models;
namespace fs = std::filesystem;

namespace {

std::string allo_scratch(const std::string& name) {
  static const std::string dir = test::scratch_dir("allo_model");
  return dir + "/" + name;
}

// Views and poses of a short walk in a real maze, in the frame of its first pose.
struct Walk {
  std::vector<std::vector<std::uint8_t>> views;
  std::vector<env::Pose> poses;
};

Walk short_walk(int steps) {
  env::MazeConfig mc;
  mc.rooms_rows = 2;
  mc.rooms_cols = 2;
  mc.room_tiles = 4;
  env::Environment environment(env::generate_maze(mc, 3));
  environment.reset();
  const env::Pose origin = environment.ground_truth().pose;
  Walk walk;
  const env::Action actions[] = {env::Action::TurnLeft, env::Action::Forward, env::Action::TurnRight};
  for (int t = 0; t < steps; ++t) {
    if (t > 0) environment.step(actions[t % 3]);
    walk.views.emplace_back(environment.observation().rgb.begin(), environment.observation().rgb.end());
    walk.poses.push_back(to_place_frame(origin, environment.ground_truth().pose));
  }
  return walk;
}

}  // namespace

TEST_CASE("place frame conversion inverts and puts the origin at (0, 0, 0)", "[allo]") {
  for (int dir = 0; dir < 4; ++dir) {
    const env::Pose origin{5, 7, dir};
    CHECK(to_place_frame(origin, origin) == env::Pose{0, 0, 0});
    const env::Pose ahead{origin.x + env::direction_vector(dir).x, origin.y + env::direction_vector(dir).y, dir};
    CHECK(to_place_frame(origin, ahead) == env::Pose{1, 0, 0});  // +x is the origin's heading
    for (const env::Pose p : {env::Pose{2, 9, 1}, env::Pose{8, 3, 3}, env::Pose{5, 6, 0}}) {
      CHECK(from_place_frame(origin, to_place_frame(origin, p)) == p);
    }
  }
}

TEST_CASE("view cells are the place-frame cells the environment shows", "[allo]") {
  AllocentricModel model(test::tiny_allo_model());
  const int half = model->config().grid / 2;
  const env::Pose origin{10, 10, 2};
  for (const env::Pose world : {env::Pose{10, 10, 2}, env::Pose{12, 9, 0}, env::Pose{8, 11, 3}, env::Pose{11, 13, 1}}) {
    const env::Pose local = to_place_frame(origin, world);
    const torch::Tensor cells = model->view_cells(torch::tensor({int64_t{local.x}, int64_t{local.y}, int64_t{local.dir}}).reshape({1, 3}));
    for (int j = 0; j < 7; ++j) {
      for (int i = 0; i < 7; ++i) {
        const env::Vec2 w = env::view_to_world(world, i, j);
        const env::Pose cell = to_place_frame(origin, {w.x, w.y, 0});
        const bool inside = std::abs(cell.x) <= half && std::abs(cell.y) <= half;
        const int64_t expected = inside ? (cell.y + half) * model->config().grid + (cell.x + half) : model->config().cells();
        CHECK(cells[0][j * 7 + i].item<int64_t>() == expected);
      }
    }
  }
}

TEST_CASE("fusion is the product of Gaussians with floored factors, only where the view shows", "[allo]") {
  AlloModelConfig config = test::tiny_allo_model();
  config.variance_floor = 0.01;
  AllocentricModel model(config);
  const PlaceBelief prior = model->prior(1);
  const int64_t d = config.cell_latent;
  // Cell 0 gets N(2, 0.25); cell 1 gets N(-1, 1e-4), whose variance the floor lifts to 0.01; the
  // other 47 view cells fall outside the grid.
  ViewEvidence e;
  std::vector<int64_t> cells(49, config.cells());
  cells[0] = 0;
  cells[1] = 1;
  e.cells = torch::tensor(cells).reshape({1, 49});
  e.mean = torch::zeros({1, 49, d});
  e.precision = torch::ones({1, 49, d});
  e.mean[0][0].fill_(2.0);
  e.precision[0][0].fill_(4.0);
  e.mean[0][1].fill_(-1.0);
  e.precision[0][1].fill_(1e4);
  const PlaceBelief after = model->fuse(prior, e);
  // Prior N(0, 1) x N(2, 1/4): precision 5, mean (0 * 1 + 2 * 4) / 5.
  CHECK(after.precision[0][0][0].item<float>() == Approx(5.0));
  CHECK(after.mean[0][0][0].item<float>() == Approx(1.6));
  // N(0, 1) x N(-1, max(1e-4, 0.01)): precision 101, mean -100 / 101.
  CHECK(after.precision[0][1][0].item<float>() == Approx(101.0));
  CHECK(after.mean[0][1][0].item<float>() == Approx(-100.0 / 101.0));
  // Cells the view does not show keep the prior.
  CHECK(after.mean[0][2].abs().sum().item<float>() == 0.0f);
  CHECK(after.precision[0][2].sub(1.0).abs().sum().item<float>() == 0.0f);
  // Fusing again floors the belief's own variance: 1/101 < 0.01, so it counts as precision 100.
  const PlaceBelief twice = model->fuse(after, e);
  CHECK(twice.precision[0][1][0].item<float>() == Approx(200.0));
  // The KL to the prior is that of the changed cells only, in closed form.
  const double var = 1.0 / 5.0;
  const double kl_cell0 = 0.5 * (1.6 * 1.6 + var - std::log(var) - 1.0);
  const double var1 = 1.0 / 101.0, m1 = -100.0 / 101.0;
  const double kl_cell1 = 0.5 * (m1 * m1 + var1 - std::log(var1) - 1.0);
  CHECK(model->kl_to_prior(after)[0].item<double>() == Approx(d * (kl_cell0 + kl_cell1)).epsilon(1e-4));
  // fusion_gain computes KL(fused || before) on the shown cells: it equals the full KL.
  CHECK(model->fusion_gain(prior, e)[0].item<double>() == Approx(model->kl(after, prior)[0].item<double>()).epsilon(1e-4));
  // precision_gain is 0.5 log(precision after / before) over the cells in the grid, and falls as
  // the cells become known.
  const double cell0 = 0.5 * std::log(5.0), cell1 = 0.5 * std::log(101.0);
  CHECK(model->precision_gain(prior, e)[0].item<double>() == Approx(d * (cell0 + cell1)).epsilon(1e-4));
  const double known = model->precision_gain(twice, e)[0].item<double>();
  CHECK(known < model->precision_gain(after, e)[0].item<double>());
  CHECK(model->precision_gain(after, e)[0].item<double>() < model->precision_gain(prior, e)[0].item<double>());
  CHECK(known > 0.0);
}

TEST_CASE("encode, decode and render have the documented shapes and gradients", "[allo]") {
  torch::manual_seed(0);
  AllocentricModel model(test::tiny_allo_model());
  const Walk walk = short_walk(5);
  torch::Tensor images = torch::empty({5, 56, 56, 3}, torch::kUInt8);
  for (int t = 0; t < 5; ++t) std::memcpy(images[t].data_ptr(), walk.views[t].data(), walk.views[t].size());
  const torch::Tensor x = images.to(torch::kFloat).div(255.0).permute({0, 3, 1, 2}).contiguous();
  std::vector<int64_t> flat;
  for (const env::Pose& p : walk.poses) flat.insert(flat.end(), {p.x, p.y, p.dir});
  const torch::Tensor poses = torch::tensor(flat).reshape({5, 3});
  const ViewEvidence e = model->encode(x, poses);
  CHECK(e.cells.sizes() == torch::IntArrayRef({5, 49}));
  CHECK(e.mean.sizes() == torch::IntArrayRef({5, 49, 2}));
  CHECK((e.precision > 0).all().item<bool>());
  PlaceBelief belief = model->prior(1);
  for (int t = 0; t < 5; ++t) belief = model->fuse(belief, {e.cells.narrow(0, t, 1), e.mean.narrow(0, t, 1), e.precision.narrow(0, t, 1)});
  const RoomFeatures room = model->decode_room(model->sample(belief), belief);
  CHECK(room.cells.sizes() == torch::IntArrayRef({1, model->config().cells() + 1, 8}));
  CHECK(room.descriptor.sizes() == torch::IntArrayRef({1, 8}));
  const torch::Tensor views = model->render(room, poses.unsqueeze(0));
  CHECK(views.sizes() == torch::IntArrayRef({1, 5, 3, 56, 56}));
  CHECK((views.min().item<float>() >= 0.0f));
  CHECK((views.max().item<float>() <= 1.0f));
  ((views - x.unsqueeze(0)).pow(2).sum() + model->kl_to_prior(belief).sum()).backward();
  for (const auto& p : model->named_parameters()) {
    INFO(p.key());
    REQUIRE(p.value().grad().defined());
    CHECK(torch::isfinite(p.value().grad()).all().item<bool>());
  }
  CHECK(model->named_parameters()["enc_patch.weight"].grad().abs().sum().item<float>() > 0.0f);
}

TEST_CASE("allocentric checkpoints round trip; wrong files fail with one clear line", "[allo]") {
  torch::manual_seed(1);
  AllocentricModel model(test::tiny_allo_model());
  const std::string path = allo_scratch("model.pt");
  save_checkpoint(path, model, nullptr, 42, {{"note", "test"}});
  const AlloCheckpoint loaded = load_checkpoint<models::AllocentricModel>(path);
  CHECK(loaded.step == 42);
  CHECK(loaded.run["note"] == "test");
  CHECK(loaded.model->config().to_json() == model->config().to_json());
  const auto a = model->named_parameters(), b = loaded.model->named_parameters();
  for (const auto& p : a) CHECK(torch::equal(p.value(), b[p.key()]));

  CHECK_THROWS_WITH(load_checkpoint<models::AllocentricModel>(allo_scratch("missing.pt")), Catch::Contains("missing.pt"));
  const std::string bytes = [&] {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }();
  {
    std::ofstream out(allo_scratch("truncated.pt"), std::ios::binary);
    out << bytes.substr(0, bytes.size() / 2);
  }
  CHECK_THROWS_AS(load_checkpoint<models::AllocentricModel>(allo_scratch("truncated.pt")), FormatError);
  // An egocentric checkpoint is not an allocentric one, and the other way round.
  EgoModelConfig ego_config;
  ego_config.architecture = "tile";
  ego_config.channels = {8, 8};
  EgocentricModel ego(ego_config);
  save_checkpoint(allo_scratch("ego.pt"), ego, nullptr, 1, {});
  CHECK_THROWS_WITH(load_checkpoint<models::AllocentricModel>(allo_scratch("ego.pt")), Catch::Contains("not an allocentric-model checkpoint"));
  CHECK_THROWS_WITH(load_checkpoint<models::EgocentricModel>(path), Catch::Contains("not an egocentric-model checkpoint"));
}

TEST_CASE("the Place API: independent copies, exact save and load, sorted matches", "[allo]") {
  torch::manual_seed(2);
  PlaceModel model(AllocentricModel(test::tiny_allo_model()).ptr());
  const Walk walk = short_walk(6);
  Place place = model.new_place();
  const double prior_entropy = model.entropy(place);
  for (int t = 0; t < 4; ++t) model.add_view(place, walk.views[t].data(), walk.poses[t]);
  CHECK(place.views() == 4);
  CHECK(model.entropy(place) < prior_entropy);

  const std::vector<env::Pose> candidates = room_pose_range(3);
  const std::vector<float> before = model.predict(place, candidates);
  REQUIRE(before.size() == candidates.size() * 56 * 56 * 3);
  Place copy = place;
  model.add_view(copy, walk.views[5].data(), walk.poses[5]);
  CHECK(model.predict(place, candidates) == before);  // the original did not move
  CHECK(copy.views() == 5);

  const std::string path = allo_scratch("place.belief");
  model.save_place(place, path);
  const Place loaded = model.load_place(path);
  CHECK(loaded.views() == 4);
  CHECK(model.predict(loaded, candidates) == before);
  CHECK(model.descriptor(loaded) == model.descriptor(place));
  CHECK(model.descriptor(place).size() == static_cast<std::size_t>(model.descriptor_size()));
  {
    std::ofstream out(allo_scratch("bad.belief"), std::ios::binary);
    out << "haif-place 1 grid 15 latent 2 views 4\nshort";
  }
  CHECK_THROWS_WITH(model.load_place(allo_scratch("bad.belief")), Catch::Contains("truncated"));
  {
    std::ofstream out(allo_scratch("other.belief"), std::ios::binary);
    out << "haif-place 1 grid 27 latent 4 views 1\n";
  }
  CHECK_THROWS_WITH(model.load_place(allo_scratch("other.belief")), Catch::Contains("grid 27"));

  const auto matches = model.best_matching_poses(place, walk.views[2].data(), candidates, 5);
  REQUIRE(matches.size() == 5);
  for (std::size_t i = 1; i < matches.size(); ++i) CHECK(matches[i - 1].error <= matches[i].error);
  CHECK(matches[0].error == Approx(model.prediction_error(place, walk.views[2].data(), matches[0].pose)));

  const PlaceEvaluation evaluation = model.evaluate(place, candidates);
  CHECK(evaluation.views == before);
  REQUIRE(evaluation.info_gain.size() == candidates.size());
  for (float g : evaluation.info_gain) CHECK(g >= -1e-4f);
}
