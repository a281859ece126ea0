#include <catch2/catch.hpp>

#include <cstdint>
#include <string>
#include <vector>

#include "haif/core/error.hpp"
#include "haif/core/knobs.hpp"

namespace knobs = haif::knobs;

namespace {

struct Toy {
  int size = 4;
  double rate = 0.5;
  std::uint64_t seed = 7;
  std::string mode = "fast";
  bool loud = false;
  std::vector<int> colour = {1, 2, 3};
  int width = 3;
  int late = 0;
};

// One toy table, as a config names its knobs: a top-level section and "extra.*".
template <class Config, class Visit>
void for_each_toy_knob(Config& c, Visit&& visit) {
  visit("size", c.size, knobs::closed(1, 10, "expected 1..10"));
  visit("rate", c.rate, knobs::open(0, 1, "expected (0, 1)"));
  visit("seed", c.seed, knobs::anything());
  visit("mode", c.mode, knobs::one_of({"fast", "slow"}));
  visit("extra.loud", c.loud, knobs::anything());
  visit("extra.colour", c.colour, knobs::list_of(3, 0, 255, "expected 3 values in 0..255"));
  visit("extra.width", c.width, knobs::odd_in(1, 15, "expected odd in 1..15"));
  visit("late", c.late, knobs::omitted_at_default(knobs::at_least(0)));
}

Toy read_toy(const nlohmann::json& json) {
  Toy toy;
  haif::ConfigReader top(json, "toy");
  knobs::Reader reader(top);
  for_each_toy_knob(toy, reader);
  reader.finish();
  for_each_toy_knob(toy, knobs::Checker{"toy."});
  return toy;
}

std::string toy_error_of(const nlohmann::json& json) {
  try {
    read_toy(json);
  } catch (const haif::ConfigError& e) {
    return e.what();
  }
  return "";
}

nlohmann::json write_toy(const Toy& toy) {
  const Toy defaults_toy;
  nlohmann::json defaults = nlohmann::json::object();
  for_each_toy_knob(defaults_toy, knobs::Writer{defaults});
  nlohmann::json out = nlohmann::json::object();
  for_each_toy_knob(toy, knobs::Writer{out, &defaults});
  return out;
}

}  // namespace

TEST_CASE("a field table reads its keys, sections included, and keeps the defaults of absent ones") {
  const Toy toy = read_toy({{"size", 9}, {"extra", {{"loud", true}, {"width", 5}}}});
  CHECK(toy.size == 9);
  CHECK(toy.loud);
  CHECK(toy.width == 5);
  CHECK(toy.rate == 0.5);
  CHECK(toy.colour == std::vector<int>{1, 2, 3});
}

TEST_CASE("a field table writes every knob under its key and leaves a late knob out at its default") {
  Toy toy;
  const nlohmann::json written = write_toy(toy);
  CHECK(written == nlohmann::json{{"size", 4}, {"rate", 0.5}, {"seed", 7}, {"mode", "fast"},
                                  {"extra", {{"loud", false}, {"colour", {1, 2, 3}}, {"width", 3}}}});
  toy.late = 2;
  CHECK(write_toy(toy)["late"] == 2);
  CHECK(read_toy(write_toy(toy)).late == 2);
}

TEST_CASE("a bad knob is a one-line ConfigError naming its key and the value") {
  CHECK(toy_error_of({{"size", 11}}) == "toy.size: expected 1..10, got 11");
  CHECK(toy_error_of({{"rate", 1.0}}) == "toy.rate: expected (0, 1), got 1");
  CHECK(toy_error_of({{"mode", "medium"}}) == "toy.mode: expected \"fast\" or \"slow\", got \"medium\"");
  CHECK(toy_error_of({{"extra", {{"width", 4}}}}) == "toy.extra.width: expected odd in 1..15, got 4");
  CHECK(toy_error_of({{"extra", {{"colour", {1, 2}}}}}) == "toy.extra.colour: expected 3 values in 0..255");
  CHECK(toy_error_of({{"extra", {{"colour", {1, 2, 256}}}}}) == "toy.extra.colour: expected 3 values in 0..255, got 256");
  CHECK(toy_error_of({{"late", -1}}) == "toy.late: expected >= 0, got -1");
  CHECK(toy_error_of({{"size", "big"}}) == "toy.size: expected an integer, got \"big\"");
}

TEST_CASE("a field table rejects a key it does not name, in a section too, with a close match") {
  CHECK(toy_error_of({{"sise", 3}}) == "toy.sise: unknown key (did you mean 'size'?)");
  CHECK(toy_error_of({{"extra", {{"lound", true}}}}) == "toy.extra.lound: unknown key (did you mean 'loud'?)");
  CHECK(toy_error_of({{"extra", 3}}).rfind("toy.extra: expected a JSON object", 0) == 0);
}

TEST_CASE("range rules keep their ends open or closed") {
  CHECK_NOTHROW(knobs::check("k", 1.0, knobs::open_closed(0, 1, "t")));
  CHECK_THROWS_WITH(knobs::check("k", 0.0, knobs::open_closed(0, 1, "t")), "k: t, got 0");
  CHECK_NOTHROW(knobs::check("k", 0.0, knobs::closed(0, 1, "t")));
  CHECK_THROWS_AS(knobs::check("k", 0.0, knobs::above(0, "t")), haif::ConfigError);
  CHECK_THROWS_WITH(knobs::check("k", std::int64_t{1} << 53, knobs::closed(0, 10, "t")), "k: t, got 9007199254740992");
  CHECK_NOTHROW(knobs::check("k", std::vector<std::string>{"a", "b"}, knobs::one_of({"a", "b"})));
  CHECK_THROWS_WITH(knobs::check("k", std::vector<std::string>{"a", "c"}, knobs::one_of({"a", "b"})), "k: expected \"a\" or \"b\", got \"c\"");
  CHECK(knobs::split_key("a.b") == std::pair<std::string, std::string>{"a", "b"});
  CHECK(knobs::split_key("b") == std::pair<std::string, std::string>{"", "b"});
}
