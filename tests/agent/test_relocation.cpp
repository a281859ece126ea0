// The doubt after an unannounced move (agent/active/src/relocation/): the hypotheses' weights,
// pruning and settling, and both relocations on a hand-made world of look-alike rooms.
#include <catch2/catch.hpp>

#include "relocation/map_relocation.hpp"
#include "relocation/place_model_relocation.hpp"
#include "test_support.hpp"
#include "world_support.hpp"

namespace haif {
namespace {

using active::Hypotheses;
using active::Hypothesis;
using active::HypothesisKind;

Hypothesis in_map_at(const env::Pose& pose, double error) {
  Hypothesis h;
  h.kind = HypothesisKind::NewPlaceInMap;
  h.pose = pose;
  h.summed_error = error;
  return h;
}

TEST_CASE("hypotheses weigh exp(-error / T), and map evidence prunes those behind the best by the margin", "[agent][relocation]") {
  models::PlaceModel model(test::source_dir() + "/weights/allo.pt");
  const active::AgentConfig config;
  active::Places places(model, config);
  Hypotheses hypotheses(config.relocation);
  hypotheses.start({in_map_at({0, 0, 0}, 0.1), in_map_at({5, 0, 0}, 0.1), in_map_at({9, 0, 0}, 0.1)}, Hypotheses::Pruning::ByMapEvidence, 0.1);
  CHECK(hypotheses.active());
  CHECK(hypotheses.all().size() == 4);  // and a new map
  hypotheses.add_evidence([](const Hypothesis& h) { return !h.in_map() ? 0.25 : h.pose.x == 0 ? 0.0 : h.pose.x == 5 ? 0.01 : 0.5; });
  REQUIRE(hypotheses.all().size() == 2);
  CHECK(hypotheses.best().pose.x == 0);
  CHECK(hypotheses.all()[1].pose.x == 5);
  const double ratio = std::exp(-0.01 / config.relocation.temperature);
  CHECK(hypotheses.best().probability == Approx(1.0 / (1.0 + ratio)));
  // Followed through the agent's motion: a bump leaves them where they were.
  hypotheses.follow(env::Action::Forward, true, nullptr, places, 0.0);
  CHECK(hypotheses.best().pose == env::Pose{0, 0, 0});
  hypotheses.follow(env::Action::Forward, false, nullptr, places, 0.0);
  CHECK(hypotheses.best().pose == env::Pose{1, 0, 0});
  CHECK(hypotheses.steps() == 2);
  // Settling on a new place in the map begins it there.
  const active::Settlement s = hypotheses.settle(places);
  CHECK(s.kind == HypothesisKind::NewPlaceInMap);
  CHECK(s.map_pose == env::Pose{1, 0, 0});
  CHECK(places.current() == s.place);
  CHECK(places.place(s.place).origin == env::Pose{1, 0, 0});
  CHECK_FALSE(hypotheses.active());
}

TEST_CASE("by probability, hypotheses far behind the best are pruned", "[agent][relocation]") {
  const active::AgentConfig config;
  Hypotheses hypotheses(config.relocation);
  hypotheses.start({in_map_at({0, 0, 0}, 0.0), in_map_at({1, 0, 0}, 0.01), in_map_at({2, 0, 0}, 0.2)}, Hypotheses::Pruning::ByProbability, 0.5);
  REQUIRE(hypotheses.all().size() == 2);  // exp(-20) and the new map's exp(-50) are negligible
  CHECK(hypotheses.best().pose.x == 0);
}

// The agent stands in a world, turns and steps as the relocation asks, and sees every cell.
struct Walker {
  const test::World& world;
  env::Pose pose;
  env::Action last = env::Action::NoOp;
  bool collided = false;

  void act(env::Action a) {
    last = a;
    const env::Pose next = active::advance(pose, a);
    collided = a == env::Action::Forward && world.at(next.x, next.y) == '#';
    if (!collided) pose = next;
  }
  bool wall_ahead() const {
    const env::Pose next = active::advance(pose, env::Action::Forward);
    return world.at(next.x, next.y) == '#';
  }
};

struct Explored {
  test::World world = test::two_rooms('r', 'b', 'r');  // look-alike rooms; their corridors differ
  test::Memory memory = test::seen(world);
  std::set<std::pair<int, int>> free_cells;
  models::PlaceModel model{test::source_dir() + "/weights/allo.pt"};
  active::AgentConfig config;
  active::Places places{model, config};

  Explored() {
    for (const env::Vec2& c : memory.free_cells) free_cells.insert({c.x, c.y});
  }
  active::RelocationScene scene(const Walker& walker) {
    return active::RelocationScene{places, memory.map, memory.colours, free_cells, [](const env::Pose& p) { return p.x < 7 ? 0 : 1; },
                                   [&walker] { return walker.wall_ahead(); }};
  }
};

// Runs the doubt from `start` until it settles (at most `limit` steps); the walker ends where the
// agent stands then.
std::optional<active::Settlement> relocate(active::Relocation& relocation, Explored& e, Walker& walker, int limit) {
  relocation.moved();
  for (int step = 0; step < limit; ++step) {
    const test::World::View v = walker.world.view(walker.pose);
    const active::ViewColours colours = active::tile_colours(v.rgb.data());
    const active::LostView view{v.objects, colours, v.rgb.data(), env::Odometry{walker.pose.x, walker.pose.y, walker.pose.dir}, walker.last, walker.collided};
    const active::DoubtStep next = relocation.step(e.scene(walker), view);
    if (const auto* settled = std::get_if<active::Settlement>(&next)) return *settled;
    walker.act(std::get<active::DoubtAction>(next).action);
  }
  return std::nullopt;
}

TEST_CASE("relocation by the map tells look-alike rooms apart by looking where they differ, and settles on the true pose", "[agent][relocation]") {
  Explored e;
  e.places.begin_place({2, 2, 0});
  e.places.begin_place({10, 2, 0});
  const std::unique_ptr<active::Relocation> relocation = active::Relocation::make(e.config);
  // Moved into the second room, facing north: the view is the first room's from (2, 2) too.
  Walker walker{e.world, {10, 2, 3}};
  const test::World::View first = e.world.view(walker.pose);
  const active::MapMatcher matcher(e.memory.map, e.memory.colours, true);
  REQUIRE(matcher.compare(first.objects, active::tile_colours(first.rgb.data()), {2, 2, 3}).contradicted == 0);
  const std::optional<active::Settlement> settled = relocate(*relocation, e, walker, e.config.relocation.max_steps + 1);
  REQUIRE(settled);
  CHECK(settled->kind == HypothesisKind::Remembered);
  CHECK(settled->place == 1);
  CHECK(settled->map_pose == walker.pose);
  CHECK_FALSE(relocation->lost());
  // Once settled, a view the map contradicts reopens the doubt, at most max_rechecks times.
  const test::World::View v = e.world.view({2, 2, 1});
  int reopened = 0;
  for (int k = 0; k < 5; ++k) reopened += relocation->recheck(e.scene(walker), v.objects, active::tile_colours(v.rgb.data()), {2, 3, 1}).has_value();
  CHECK(reopened == e.config.relocation.max_rechecks);
  CHECK(relocation->lost());
}

TEST_CASE("relocation by the place model ends within max_steps, on a new map when no remembered place is near", "[agent][relocation]") {
  Explored e;
  e.config = active::AgentConfig::preset_named("authors");
  e.config.relocation.max_steps = 3;
  Walker walker{e.world, {10, 2, 3}};
  const std::unique_ptr<active::Relocation> alone = active::Relocation::make(e.config);
  const std::optional<active::Settlement> none_near = relocate(*alone, e, walker, 1);
  REQUIRE(none_near);  // no place has stood anywhere: only the new map is left, at once
  CHECK(none_near->kind == HypothesisKind::NewMap);
  for (const env::Pose& p : {env::Pose{2, 2, 0}, env::Pose{3, 3, 1}, env::Pose{10, 2, 2}}) {
    const test::World::View v = e.world.view(p);
    e.places.observe(v.rgb.data(), p, -1, false);
  }
  const std::unique_ptr<active::Relocation> relocation = active::Relocation::make(e.config);
  const std::optional<active::Settlement> settled = relocate(*relocation, e, walker, e.config.relocation.max_steps + 1);
  CHECK(settled);
  CHECK(dynamic_cast<active::PlaceModelRelocation*>(relocation.get()) != nullptr);
}

}  // namespace
}  // namespace haif
