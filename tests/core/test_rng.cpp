#include <set>

#include <catch2/catch.hpp>

#include "haif/core/rng.hpp"

using namespace haif;

TEST_CASE("rng: MT19937 init_by_array matches the reference implementation's test vector", "[core][rng]") {
  // mt19937ar.c, init_by_array({0x123, 0x234, 0x345, 0x456}): the first five outputs.
  Mt19937 mt;
  mt.seed_by_array({0x123, 0x234, 0x345, 0x456});
  const std::uint32_t expected[] = {1067595299u, 955945823u, 477289528u, 4107218783u, 4228976476u};
  for (std::uint32_t value : expected) CHECK(mt.next_u32() == value);
}

TEST_CASE("rng: MT19937 scalar seeding matches std::mt19937", "[core][rng]") {
  Mt19937 ours(5489u);
  std::mt19937 standard(5489u);
  for (int i = 0; i < 2000; ++i) REQUIRE(ours.next_u32() == standard());
}

TEST_CASE("rng: gym seed words are the little-endian words of SHA-512 of the decimal seed", "[core][rng]") {
  CHECK(gym_seed_words(0) == std::vector<std::uint32_t>{547404849u, 309914516u});
  CHECK(gym_seed_words(218) == std::vector<std::uint32_t>{2245089649u, 2961475081u});
  CHECK(gym_seed_words(100000) == std::vector<std::uint32_t>{1524156157u, 243527852u});
}

TEST_CASE("rng: legacy randint stays in range, covers it, and never draws for a single value", "[core][rng]") {
  auto a = LegacyRandomState::from_gym_seed(5);
  auto b = LegacyRandomState::from_gym_seed(5);
  std::set<std::int64_t> seen;
  for (int i = 0; i < 2000; ++i) {
    const auto v = a.randint(3, 10);
    REQUIRE(v >= 3);
    REQUIRE(v < 10);
    seen.insert(v);
    CHECK(a.randint(7, 8) == 7);  // no draw: both generators stay in step
    REQUIRE(b.randint(3, 10) == v);
  }
  CHECK(seen.size() == 7);
  CHECK_THROWS(a.randint(4, 4));
}

TEST_CASE("rng: Rng is deterministic per seed and its draws stay in range", "[core][rng]") {
  Rng a(42), b(42), c(43);
  bool differs = false;
  for (int i = 0; i < 1000; ++i) {
    const auto x = a.uniform_int(-3, 3);
    REQUIRE(x == b.uniform_int(-3, 3));
    REQUIRE(x >= -3);
    REQUIRE(x <= 3);
    differs |= x != c.uniform_int(-3, 3);
    const double u = a.uniform();
    REQUIRE(u == b.uniform());
    REQUIRE(u >= 0.0);
    REQUIRE(u < 1.0);
  }
  CHECK(differs);
  CHECK(derive_seed(1, 2) != derive_seed(2, 1));
}

TEST_CASE("rng: a restored state draws what the saved generator would have, a normal's spare included", "[core][rng]") {
  Rng a(42);
  a.normal();  // leaves a spare normal behind
  const std::vector<std::uint64_t> saved = a.state();
  const double next_normal = a.normal(), next_uniform = a.uniform();
  Rng b(7);
  b.restore(saved);
  CHECK(b.normal() == next_normal);
  CHECK(b.uniform() == next_uniform);
  CHECK_THROWS_WITH(b.restore({1, 2, 3}), Catch::Contains("expected 6 words"));
}
