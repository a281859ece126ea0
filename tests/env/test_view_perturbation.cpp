// Perturbed views: each perturbation changes the RGB the agent gets and nothing else (the
// symbolic view, the environment's own observation and ground truth stay exact), deterministic
// per seed and frame, whatever the thread count or the order frames are asked for.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <thread>
#include <vector>

#include "haif/core/rng.hpp"
#include "haif/env/environment.hpp"
#include "haif/env/maze_config.hpp"
#include "haif/perturb/perturbed_observations.hpp"

using namespace haif;
using namespace haif::perturb;

namespace {

using View = std::array<std::uint8_t, env::kViewBytes>;

env::Maze view_maze(std::uint64_t seed) { return env::generate_maze(env::MazeConfig{}, seed); }

std::vector<env::Action> view_actions(std::uint64_t seed, int n) {
  Rng rng(seed);
  std::vector<env::Action> actions;
  for (int i = 0; i < n; ++i) actions.push_back(static_cast<env::Action>(rng.uniform_int(0, 2)));
  return actions;
}

// The agent's views of one episode under `spec`.
std::vector<View> agent_views(const PerturbSpec& spec, std::uint64_t maze_seed, int steps) {
  env::Environment environment(view_maze(maze_seed));
  PerturbedObservations perturbed(spec, perturbation_seed(maze_seed));
  std::vector<View> views = {perturbed.next(environment.reset()).rgb};
  for (const env::Action a : view_actions(maze_seed, steps)) views.push_back(perturbed.next(environment.step(a)).rgb);
  return views;
}

View flat_view(std::uint8_t value) {
  View v;
  v.fill(value);
  return v;
}

}  // namespace

TEST_CASE("each view perturbation changes only the RGB the agent gets", "[env][perturb]") {
  const char* const specs[] = {"noise=16", "brightness=0.3", "contrast=0.4", "hue=20", "blur=1", "patches=2,patch_size=8", "drop=0.5", "views=moderate"};
  for (const char* text : specs) {
    INFO(text);
    const PerturbSpec spec = parse_perturb_spec(text, "test");
    env::Environment clean(view_maze(7));
    env::Environment watched(view_maze(7));
    PerturbedObservations perturbed(spec, perturbation_seed(7));
    clean.reset();
    const env::Observation* agent = &perturbed.next(watched.reset());
    int changed = 0;
    for (const env::Action a : view_actions(3, 120)) {
      const env::Observation& truth = watched.observation();
      // Exact: the environment's own observation, the symbolic view and every non-pixel signal
      // but the odometry, which view perturbations leave exact too.
      CHECK(truth.rgb == clean.observation().rgb);
      CHECK(agent->symbolic == truth.symbolic);
      CHECK(agent->odometry == truth.odometry);
      CHECK(agent->motion == truth.motion);
      CHECK(agent->collision == truth.collision);
      CHECK(agent->step == truth.step);
      CHECK(agent->reward == truth.reward);
      CHECK(agent->done == truth.done);
      CHECK(watched.ground_truth().pose == clean.ground_truth().pose);
      CHECK(watched.ground_truth().visible_cells == clean.ground_truth().visible_cells);
      changed += agent->rgb != truth.rgb ? 1 : 0;
      clean.step(a);
      agent = &perturbed.next(watched.step(a));
    }
    // Every frame differs for all but the drops, which black out about half of them.
    CHECK(changed >= (std::string(text) == "drop=0.5" ? 40 : 110));
  }
}

TEST_CASE("the same seed gives the same perturbed bytes, another seed others", "[env][perturb]") {
  const PerturbSpec spec = level("severe");
  const auto a = agent_views(spec, 100000, 200);
  CHECK(a == agent_views(spec, 100000, 200));
  // The maze is the same; only the perturbation seed differs.
  env::Environment environment(view_maze(100000));
  PerturbedObservations other(spec, perturbation_seed(100001));
  std::vector<View> b = {other.next(environment.reset()).rgb};
  for (const env::Action act : view_actions(100000, 200)) b.push_back(other.next(environment.step(act)).rgb);
  REQUIRE(a.size() == b.size());
  int same = 0;
  for (std::size_t k = 0; k < a.size(); ++k) same += a[k] == b[k] ? 1 : 0;
  CHECK(same < 40);  // dropped frames are black under both seeds
}

TEST_CASE("perturbed views do not depend on threads or on the order frames are asked for", "[env][perturb]") {
  const PerturbSpec spec = level("moderate");
  std::vector<std::vector<View>> alone;
  for (std::uint64_t s = 0; s < 4; ++s) alone.push_back(agent_views(spec, 200 + s, 80));
  std::vector<std::vector<View>> threaded(4);
  std::vector<std::thread> threads;
  for (std::uint64_t s = 0; s < 4; ++s) threads.emplace_back([&, s] { threaded[s] = agent_views(spec, 200 + s, 80); });
  for (auto& t : threads) t.join();
  CHECK(alone == threaded);

  const ViewPerturber perturber(spec.view, 42);
  View forward = flat_view(90), backward = flat_view(90), again = flat_view(90);
  perturber.apply(3, forward.data());
  for (std::uint64_t frame : {9u, 5u, 1u}) {
    View scratch = flat_view(90);
    perturber.apply(frame, scratch.data());
  }
  perturber.apply(3, backward.data());
  perturber.apply(3, again.data());
  CHECK(forward == backward);
  CHECK(forward == again);
}

TEST_CASE("dropped frames are black at the set rate, and dropped() says which", "[env][perturb]") {
  const ViewPerturber perturber(parse_perturb_spec("drop=0.05,noise=4", "test").view, 11);
  int dropped = 0;
  const int frames = 8000;
  for (int k = 0; k < frames; ++k) {
    View v = flat_view(128);
    perturber.apply(static_cast<std::uint64_t>(k), v.data());
    const bool black = v == flat_view(0);
    CHECK(black == perturber.dropped(static_cast<std::uint64_t>(k)));
    dropped += black ? 1 : 0;
  }
  // 400 expected; 5 standard deviations is about ±97.
  CHECK(dropped > 300);
  CHECK(dropped < 500);
}

TEST_CASE("noise has the set sigma, brightness and contrast stay in their ranges", "[env][perturb]") {
  const ViewPerturber noise(parse_perturb_spec("noise=16", "test").view, 5);
  View v = flat_view(128);
  noise.apply(0, v.data());
  double sum = 0.0, sum2 = 0.0;
  for (const std::uint8_t x : v) {
    sum += x - 128.0;
    sum2 += (x - 128.0) * (x - 128.0);
  }
  const double n = static_cast<double>(v.size());
  CHECK(std::abs(sum / n) < 1.0);
  CHECK(std::sqrt(sum2 / n) == Approx(16.0).epsilon(0.05));

  const ViewPerturber brightness(parse_perturb_spec("brightness=0.3", "test").view, 5);
  int low = 255, high = 0;
  for (std::uint64_t k = 0; k < 400; ++k) {
    View b = flat_view(100);
    brightness.apply(k, b.data());
    for (const std::uint8_t x : b) CHECK(x == b[0]);  // one gain per frame
    low = std::min<int>(low, b[0]);
    high = std::max<int>(high, b[0]);
  }
  CHECK(low >= 70);
  CHECK(high <= 130);
  CHECK(low <= 73);  // the whole range is drawn
  CHECK(high >= 127);

  // A constant frame has no contrast to stretch.
  const ViewPerturber contrast(parse_perturb_spec("contrast=0.9", "test").view, 5);
  View c = flat_view(77);
  contrast.apply(0, c.data());
  CHECK(c == flat_view(77));
}

TEST_CASE("the hue turns coloured pixels by the set angle, one sign per episode, and leaves greys", "[env][perturb]") {
  const ViewPerturbation hue = parse_perturb_spec("hue=120", "test").view;
  int positive = 0;
  for (std::uint64_t seed = 0; seed < 64; ++seed) {
    const ViewPerturber perturber(hue, seed);
    CHECK(std::abs(perturber.hue_turn()) == 120.0);
    positive += perturber.hue_turn() > 0 ? 1 : 0;
    View v = flat_view(0);
    // Pixel 0 pure red, pixel 1 grey, pixel 2 white, the rest black.
    v[0] = 255;
    v[3] = v[4] = v[5] = 100;
    v[6] = v[7] = v[8] = 255;
    const View before = v;
    perturber.apply(0, v.data());
    // Red turned by +120 degrees is green, by -120 degrees blue.
    const View::value_type expected_g = perturber.hue_turn() > 0 ? 255 : 0;
    CHECK(v[0] == 0);
    CHECK(v[1] == expected_g);
    CHECK(v[2] == 255 - expected_g);
    for (std::size_t i = 3; i < v.size(); ++i) CHECK(v[i] == before[i]);
    // Every frame of the episode turns the same way.
    View later = before;
    perturber.apply(17, later.data());
    CHECK(later == v);
  }
  CHECK(positive > 16);
  CHECK(positive < 48);
}

TEST_CASE("patches occlude squares of the set size, blur spreads an edge", "[env][perturb]") {
  const ViewPerturber patches(parse_perturb_spec("patches=1,patch_size=10", "test").view, 9);
  for (std::uint64_t k = 0; k < 50; ++k) {
    View v = flat_view(0);
    patches.apply(k, v.data());
    int x0 = env::kViewPixels, y0 = env::kViewPixels, x1 = -1, y1 = -1, count = 0;
    for (int y = 0; y < env::kViewPixels; ++y) {
      for (int x = 0; x < env::kViewPixels; ++x) {
        const std::uint8_t* p = v.data() + 3 * (y * env::kViewPixels + x);
        if (p[0] == 0 && p[1] == 0 && p[2] == 0) continue;
        ++count;
        x0 = std::min(x0, x), y0 = std::min(y0, y), x1 = std::max(x1, x), y1 = std::max(y1, y);
      }
    }
    if (count == 0) continue;  // a black patch on black
    CHECK(x1 - x0 + 1 == 10);
    CHECK(y1 - y0 + 1 == 10);
    CHECK(count == 100);
  }

  const ViewPerturber blur(parse_perturb_spec("blur=1", "test").view, 9);
  View edge = flat_view(0);
  for (int y = 0; y < env::kViewPixels; ++y)
    for (int x = 28; x < env::kViewPixels; ++x)
      for (int c = 0; c < 3; ++c) edge[3 * (y * env::kViewPixels + x) + c] = 200;
  blur.apply(0, edge.data());
  const auto at = [&](int x) { return edge[3 * (10 * env::kViewPixels + x)]; };
  CHECK(at(0) == 0);
  CHECK(at(55) == 200);
  CHECK(at(27) > 0);
  CHECK(at(28) < 200);
  CHECK(at(27) < at(28));
}
