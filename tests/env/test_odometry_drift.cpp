// Odometry drift: misreports at the set rate over many steps, a heading bias that turns the
// reported heading when it rounds to a quarter turn, the exact odometry with no drift, and the
// environment's own odometry and ground truth untouched.
#include <catch2/catch.hpp>

#include <cmath>

#include "haif/core/rng.hpp"
#include "haif/env/environment.hpp"
#include "haif/env/maze_config.hpp"
#include "haif/perturb/perturbed_observations.hpp"

using namespace haif;
using namespace haif::perturb;

namespace {

env::Maze drift_maze(std::uint64_t seed) { return env::generate_maze(env::MazeConfig{}, seed); }

}  // namespace

TEST_CASE("without drift the reported odometry is the environment's", "[env][perturb][drift]") {
  env::Environment environment(drift_maze(3));
  PerturbedObservations perturbed(parse_perturb_spec("views=moderate", "test"), perturbation_seed(3));
  perturbed.next(environment.reset());
  Rng rng(1);
  for (int i = 0; i < 500; ++i) {
    const env::Observation& truth = environment.step(static_cast<env::Action>(rng.uniform_int(0, 3)));
    const env::Observation& agent = perturbed.next(truth);
    REQUIRE(agent.odometry == truth.odometry);
    REQUIRE(agent.motion == truth.motion);
  }
  // DriftedOdometry alone integrates exactly like the environment.
  env::Environment again(drift_maze(3));
  again.reset();
  DriftedOdometry exact(OdometryDrift{}, 9);
  for (int i = 0; i < 500; ++i) {
    exact.step(again.step(static_cast<env::Action>(rng.uniform_int(0, 2))).motion);
    REQUIRE(exact.odometry() == again.observation().odometry);
  }
  CHECK(exact.misreports() == 0);
}

TEST_CASE("a step or turn is misreported at the set rate, and ground truth stays exact", "[env][perturb][drift]") {
  for (const double slip : {0.02, 0.1, 0.3}) {
    INFO("slip " << slip);
    OdometryDrift drift;
    drift.slip = slip;
    PerturbSpec spec;
    spec.drift = drift;
    env::Environment clean(drift_maze(11));
    env::Environment watched(drift_maze(11));
    clean.reset();
    PerturbedObservations perturbed(spec, perturbation_seed(11));
    perturbed.next(watched.reset());
    Rng rng(5);
    int lost = 0, moving = 0, divergent = 0;
    for (int i = 0; i < 20000; ++i) {
      const auto action = static_cast<env::Action>(rng.uniform_int(0, 2));
      const env::Observation& truth = watched.step(action);
      clean.step(action);
      const env::Observation& agent = perturbed.next(truth);
      // The environment and its ground truth are those of an unperturbed twin.
      REQUIRE(truth.odometry == clean.observation().odometry);
      REQUIRE(watched.ground_truth().pose == clean.ground_truth().pose);
      REQUIRE(agent.symbolic == truth.symbolic);
      REQUIRE(agent.rgb == truth.rgb);
      REQUIRE(agent.collision == truth.collision);
      const bool moved = truth.motion.forward != 0 || truth.motion.turn != 0;
      moving += moved ? 1 : 0;
      if (moved && agent.motion == env::Motion{}) ++lost;
      if (!moved) REQUIRE(agent.motion == env::Motion{});
      if (moved && !(agent.motion == env::Motion{})) REQUIRE(agent.motion == truth.motion);
      divergent += agent.odometry == truth.odometry ? 0 : 1;
    }
    CHECK(perturbed.drift().moving_steps() == moving);
    CHECK(perturbed.drift().misreports() == lost);
    const double rate = static_cast<double>(lost) / moving;
    const double sd = std::sqrt(slip * (1 - slip) / moving);
    CHECK(std::abs(rate - slip) < 5 * sd);
    CHECK(divergent > 0);
  }
}

TEST_CASE("the heading bias turns the reported heading once it rounds to a quarter turn", "[env][perturb][drift]") {
  OdometryDrift drift;
  drift.heading_bias = 1.0;  // 45 degrees after 45 steps rounds to a quarter turn
  DriftedOdometry odometry(drift, 21);
  env::Motion still;
  for (int i = 1; i <= 44; ++i) {
    odometry.step(still);
    REQUIRE(odometry.odometry().heading == 0);
  }
  CHECK(std::abs(odometry.heading_error_degrees()) == Approx(44.0));
  odometry.step(still);  // 45 degrees: lround goes away from zero
  const int turned = odometry.odometry().heading;
  CHECK((turned == 1 || turned == 3));
  CHECK((turned == 1) == (odometry.heading_error_degrees() > 0));
  // A forward now goes along the biased heading: y moves, x does not.
  odometry.step(env::Motion{1, 0});
  CHECK(odometry.odometry().x == 0);
  CHECK(odometry.odometry().y == (turned == 1 ? 1 : -1));
  // Both signs occur across episodes.
  int positive = 0;
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    DriftedOdometry d(drift, seed);
    d.step(still);
    positive += d.heading_error_degrees() > 0 ? 1 : 0;
  }
  CHECK(positive > 5);
  CHECK(positive < 35);
}

TEST_CASE("a move (teleport) keeps the drifted odometry, as the environment keeps its own", "[env][perturb][drift]") {
  env::Environment environment(drift_maze(4));
  PerturbedObservations perturbed(parse_perturb_spec("drift=severe", "test"), perturbation_seed(4));
  perturbed.next(environment.reset());
  for (int i = 0; i < 300; ++i) perturbed.next(environment.step(i % 5 == 0 ? env::Action::TurnLeft : env::Action::Forward));
  const env::Odometry before = perturbed.current().odometry;
  const int misreports = perturbed.drift().misreports();
  environment.teleport(environment.maze().start);
  const env::Observation& after = perturbed.next(environment.observation());
  CHECK(after.odometry == before);
  CHECK(after.motion == env::Motion{});
  CHECK(perturbed.drift().misreports() == misreports);
  CHECK(perturbed.drift().steps() == 300);
}
