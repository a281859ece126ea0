// The terms of the expected free energy, each on hand-built cases (agent/active/src/free_energy.hpp).
#include <vector>

#include <catch2/catch.hpp>

#include "free_energy.hpp"
#include "haif/env/observation.hpp"
#include "haif/env/view.hpp"

namespace haif {
namespace {

using active::PolicyTerms;
using env::Action;

// Marks the map cells that view cells (i, j) show from `pose`, as `object`; every other view cell
// stays unknown.
void mark(baselines::LocalMap& map, const env::Pose& pose, const std::vector<std::pair<int, int>>& cells, env::Object object) {
  std::array<env::Object, 49> objects;
  objects.fill(env::Object::Unseen);
  for (const auto& [i, j] : cells) objects[static_cast<std::size_t>(i * env::kViewTiles + j)] = object;
  map.integrate(objects, pose);
}

TEST_CASE("G weighs each term by its knob, and a more informative or preferred policy has the lower G", "[agent][free_energy]") {
  active::AgentConfig c;
  c.w_map_gain = 1.0;
  c.w_allo_model_gain = 2.0;
  c.w_ego_gain = 0.5;
  c.w_allo_preference = 10.0;
  c.w_ego_preference = 3.0;
  PolicyTerms t;
  t.map_gain = 4.0;
  t.allo_model_gain = 1.0;
  t.ego_gain = 2.0;
  t.allo_preference = 0.5;
  t.ego_preference = 1.0;
  CHECK(active::expected_free_energy(t, c) == Approx(-(4.0 + 2.0 + 1.0 + 5.0 + 3.0)));
  PolicyTerms more = t;
  more.map_gain += 1.0;
  CHECK(active::expected_free_energy(more, c) < active::expected_free_energy(t, c));
  c.w_map_gain = 0.0;
  CHECK(active::expected_free_energy(more, c) == Approx(active::expected_free_energy(t, c)));
}

TEST_CASE("P(policy) = softmax(-gamma G): a distribution, sharper with gamma, stable for large G", "[agent][free_energy]") {
  const std::vector<double> g{-2.0, -1.0, -1.0};
  const std::vector<double> soft = active::policy_probabilities(g, 1.0);
  CHECK(soft[0] + soft[1] + soft[2] == Approx(1.0));
  CHECK(soft[0] / soft[1] == Approx(std::exp(1.0)));
  CHECK(soft[1] == Approx(soft[2]));
  CHECK(active::policy_probabilities(g, 20.0)[0] > 0.999);
  const std::vector<double> huge = active::policy_probabilities({-1e6, -1e6 + 1.0}, 2.0);
  CHECK(huge[0] == Approx(1.0 / (1.0 + std::exp(-2.0))));
  CHECK(active::policy_probabilities({}, 1.0).empty());
}

TEST_CASE("a policy is the most probable one (ties: the first) or a draw that follows the seed", "[agent][free_energy]") {
  Rng rng(1);
  CHECK(active::choose_policy({0.2, 0.4, 0.4}, false, rng) == 1);
  CHECK(active::choose_policy({}, false, rng) == -1);
  Rng a(7), b(7);
  std::vector<int> draws_a, draws_b, counts(2, 0);
  for (int k = 0; k < 200; ++k) {
    draws_a.push_back(active::choose_policy({0.9, 0.1}, true, a));
    draws_b.push_back(active::choose_policy({0.9, 0.1}, true, b));
    ++counts[static_cast<std::size_t>(draws_a.back())];
  }
  CHECK(draws_a == draws_b);
  CHECK(counts[0] > 150);
  CHECK(counts[1] > 5);
}

TEST_CASE("the map gain counts the unknown cells the views would show, once each, per action", "[agent][free_energy]") {
  baselines::LocalMap unknown;
  const env::Pose start{0, 0, 0};
  // One step ahead shows a whole 7x7 view of unknown cells; a second step adds one row of 7.
  CHECK(active::map_gain(unknown, active::policy_poses(start, {Action::Forward})) == Approx(49.0));
  CHECK(active::map_gain(unknown, active::policy_poses(start, {Action::Forward, Action::Forward})) == Approx(56.0 / 2));
  // Nothing left to learn where every cell is known.
  baselines::LocalMap known;
  std::vector<std::pair<int, int>> all;
  for (int i = 0; i < env::kViewTiles; ++i)
    for (int j = 0; j < env::kViewTiles; ++j) all.push_back({i, j});
  mark(known, start, all, env::Object::Floor);
  CHECK(active::map_gain(known, active::policy_poses(start, {Action::TurnLeft, Action::TurnLeft})) < active::map_gain(unknown, active::policy_poses(start, {Action::TurnLeft, Action::TurnLeft})));
  CHECK(active::map_gain(known, active::policy_poses(start, {})) == 0.0);
}

TEST_CASE("a known wall hides the cells behind it from the map gain's line of sight", "[agent][free_energy]") {
  baselines::LocalMap map;
  const env::Pose pose{0, 0, 0};
  CHECK(active::in_line_of_sight(map, pose, 3, 0));
  mark(map, pose, {{3, 3}}, env::Object::Wall);  // three cells straight ahead
  CHECK_FALSE(active::in_line_of_sight(map, pose, 3, 0));
  CHECK_FALSE(active::in_line_of_sight(map, pose, 3, 2));
  CHECK(active::in_line_of_sight(map, pose, 3, 3));  // the wall itself is seen
  CHECK(active::in_line_of_sight(map, pose, 0, 0));
  baselines::LocalMap open;
  // Facing north the wall is a known cell at the view's edge, hiding nothing.
  CHECK(active::map_gain(map, active::policy_poses(pose, {Action::TurnLeft})) == Approx(active::map_gain(open, active::policy_poses(pose, {Action::TurnLeft})) - 1.0));
  CHECK(active::map_gain(map, active::policy_poses(pose, {Action::TurnRight, Action::TurnLeft})) < active::map_gain(open, active::policy_poses(pose, {Action::TurnRight, Action::TurnLeft})));
}

// A float view [56][56][3] in [0, 1], black, with tile (i, j) of colour `rgb` (0..255).
std::vector<float> view_with_tile(int i, int j, std::array<float, 3> rgb) {
  std::vector<float> v(env::kViewPixels * env::kViewPixels * 3, 0.0f);
  for (int y = 0; y < env::kTilePixels; ++y)
    for (int x = 0; x < env::kTilePixels; ++x)
      for (int c = 0; c < 3; ++c)
        v[static_cast<std::size_t>(((j * env::kTilePixels + y) * env::kViewPixels + i * env::kTilePixels + x) * 3 + c)] = rgb[static_cast<std::size_t>(c)] / 255.0f;
  return v;
}

TEST_CASE("the goal preference sees a white tile anywhere in a view, and nothing else", "[agent][free_energy]") {
  const active::GoalPreference white({235, 235, 235}, {255, 255, 255});
  CHECK(white.shown_in(view_with_tile(5, 1, {255, 255, 255}).data()));
  CHECK(white.shown_in(view_with_tile(0, 6, {240, 238, 250}).data()));
  CHECK_FALSE(white.shown_in(view_with_tile(2, 2, {255, 0, 0}).data()));
  CHECK_FALSE(white.shown_in(view_with_tile(2, 2, {200, 200, 200}).data()));
  // A model's prediction may overshoot 1.0; it counts as the brightest colour, not as another one.
  CHECK(white.preferred({270.0f, 300.0f, 256.0f}));
  CHECK_FALSE(active::GoalPreference({0, 0, 0}, {10, 10, 10}).preferred({270.0f, 0.0f, 0.0f}));
}

TEST_CASE("the egocentric terms average the imagined gain over the steps kept and count preferred views", "[agent][free_energy]") {
  models::Imagination im;
  im.policies = 2;
  im.steps = 3;
  im.samples = 1;
  im.info_gain = {1.0f, 2.0f, 3.0f, 10.0f, 20.0f, 30.0f};
  im.collision_probability.assign(6, 0.0f);
  const active::GoalPreference white({235, 235, 235}, {255, 255, 255});
  const active::EgoTerms all = active::egocentric_terms(im, 1, 3, white);
  CHECK(all.gain == Approx(20.0));
  CHECK(all.preference == 0.0);
  CHECK(active::egocentric_terms(im, 0, 2, white).gain == Approx(1.5));
  CHECK(active::egocentric_terms(im, 0, 0, white).gain == 0.0);
  // With views: one of the two kept steps of policy 0 shows the white tile.
  im.has_views = true;
  const std::vector<float> black(env::kViewPixels * env::kViewPixels * 3, 0.0f);
  const std::vector<float> goal = view_with_tile(3, 3, {255, 255, 255});
  for (const std::vector<float>* v : {&black, &goal, &black, &black, &black, &black}) im.views.insert(im.views.end(), v->begin(), v->end());
  CHECK(active::egocentric_terms(im, 0, 2, white).preference == Approx(0.5));
  CHECK(active::egocentric_terms(im, 1, 3, white).preference == 0.0);
}

TEST_CASE("a policy's first predicted collision is the first step above the threshold it is given", "[agent][free_energy]") {
  models::Imagination im;
  im.policies = 1;
  im.steps = 4;
  im.collision_probability = {0.1f, 0.3f, 0.6f, 0.9f};
  CHECK(im.first_collision(0, 4, 0.5f) == 2);
  CHECK(im.first_collision(0, 4, 0.2f) == 1);
  CHECK(im.first_collision(0, 4, 0.95f) == 4);
  CHECK(im.first_collision(0, 2, 0.5f) == 2);  // no further than the policy's length
}

}  // namespace
}  // namespace haif
