// VectorCore::replay: what a training checkpoint keeps of an environment (its episode's maze seed
// and actions) must put it back where it stood, so that a resumed run steps on as the
// uninterrupted one.
#include <memory>
#include <vector>

#include <catch2/catch.hpp>

#include "haif/core/error.hpp"
#include "haif/core/rng.hpp"
#include "haif/vector_env/vector_core.hpp"

using namespace haif;
using namespace haif::vector_env;

namespace {

struct Arrays {
  explicit Arrays(int n)
      : symbolic(n * 147), final_symbolic(n * 147), reward(n), final_return(n), odometry(n * 3), motion(n * 2), step(n), final_length(n), seed(n),
        flags(new bool[4 * n]()) {}
  VectorBuffers buffers() {
    VectorBuffers out;
    out.symbolic = symbolic.data();
    out.final_symbolic = final_symbolic.data();
    out.reward = reward.data();
    const int n = static_cast<int>(reward.size());
    out.terminated = flags.get();
    out.truncated = flags.get() + n;
    out.has_final = flags.get() + 2 * n;
    out.collision = flags.get() + 3 * n;
    out.odometry = odometry.data();
    out.motion = motion.data();
    out.step = step.data();
    out.seed = seed.data();
    out.final_episode_return = final_return.data();
    out.final_episode_length = final_length.data();
    return out;
  }
  std::vector<std::uint8_t> symbolic, final_symbolic;
  std::vector<double> reward, final_return;
  std::vector<std::int32_t> odometry, motion, step, final_length;
  std::vector<std::uint64_t> seed;
  std::unique_ptr<bool[]> flags;
};

std::shared_ptr<const EnvSpec> small_spec(int max_steps) {
  auto spec = std::make_shared<EnvSpec>();
  spec->config.rooms_rows = 2;
  spec->config.rooms_cols = 2;
  spec->config.room_tiles = 3;
  spec->config.max_steps = max_steps;
  spec->observation = ObservationKind::Symbolic;
  spec->terminate_on_goal = false;
  spec->seed_first = 50;
  spec->seed_count = 4;
  return spec;
}

}  // namespace

TEST_CASE("a replayed episode stands where the stepped one stood and steps on alike", "[env][vector]") {
  const int n = 2;
  VectorCore stepped(small_spec(60), n, 50, 1), replayed(small_spec(60), n, 50, 1);
  Arrays a(n), b(n);
  stepped.reset(50, a.buffers());
  replayed.reset(50, b.buffers());
  Rng rng(3);
  std::vector<std::vector<std::int64_t>> episode(n);
  // 80 steps: each env has ended one 60-step episode and is 20 steps into its next maze.
  for (int t = 0; t < 80; ++t) {
    std::vector<std::int64_t> actions{rng.uniform_int(0, 3), rng.uniform_int(0, 3)};
    stepped.step(actions.data(), a.buffers());
    for (int i = 0; i < n; ++i) {
      if (a.flags[2 * n + i]) {
        episode[i].clear();
      } else {
        episode[i].push_back(actions[i]);
      }
    }
  }
  for (int i = 0; i < n; ++i) {
    REQUIRE(episode[i].size() == 20);
    replayed.replay(i, a.seed[i], episode[i], b.buffers());
  }
  CHECK(b.symbolic == a.symbolic);
  CHECK(b.odometry == a.odometry);
  CHECK(b.step == a.step);
  CHECK(b.seed == a.seed);
  // The next episodes come from the same seed sequence: step both past another episode end.
  for (int t = 0; t < 50; ++t) {
    std::vector<std::int64_t> actions{rng.uniform_int(0, 3), rng.uniform_int(0, 3)};
    stepped.step(actions.data(), a.buffers());
    replayed.step(actions.data(), b.buffers());
    REQUIRE(b.symbolic == a.symbolic);
    REQUIRE(b.seed == a.seed);
    REQUIRE(b.final_return == a.final_return);
  }
}

TEST_CASE("a replay that ends its episode early or holds a bad action is a format error", "[env][vector]") {
  VectorCore core(small_spec(5), 1, 50, 1);
  Arrays a(1);
  core.reset(50, a.buffers());
  CHECK_THROWS_AS(core.replay(0, 50, std::vector<std::int64_t>(6, 2), a.buffers()), FormatError);
  CHECK_THROWS_WITH(core.replay(0, 50, {0, 7}, a.buffers()), Catch::Contains("action 7 is not 0..3"));
  CHECK_THROWS_AS(core.replay(1, 50, {}, a.buffers()), UsageError);
}
