// The room-discrimination rule of `haif eval place` on beliefs whose right room is known.
#include <catch2/catch.hpp>

#include "haif/core/error.hpp"
#include "haif/env/observation.hpp"
#include "haif/training/place_evaluation.hpp"

using haif::training::belief_confused;
using View = std::vector<std::uint8_t>;

namespace {

View filled(std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  View v(haif::env::kViewBytes);
  for (std::size_t i = 0; i < v.size(); i += 3) v[i] = r, v[i + 1] = g, v[i + 2] = b;
  return v;
}

// A belief that predicts exactly `views` (bytes to [0, 1] floats, as the place model predicts).
std::vector<float> predicting(const std::vector<View>& views) {
  std::vector<float> out;
  for (const View& v : views)
    for (std::uint8_t byte : v) out.push_back(static_cast<float>(byte) / 255.0f);
  return out;
}

}  // namespace

TEST_CASE("a belief that predicts its own room is not confused; one that predicts the other room is", "[training][place]") {
  // A red room and a blue one, seen from two poses where they differ.
  const std::vector<View> red = {filled(255, 0, 0), filled(200, 0, 0)}, blue = {filled(0, 0, 255), filled(0, 0, 200)};
  CHECK_FALSE(belief_confused(predicting(red), red, blue));
  CHECK_FALSE(belief_confused(predicting(blue), blue, red));
  CHECK(belief_confused(predicting(blue), red, blue));
  CHECK(belief_confused(predicting(red), blue, red));
  // Nearer its own room than the other: not confused, even when far from both.
  CHECK_FALSE(belief_confused(predicting({filled(150, 0, 90), filled(150, 0, 90)}), red, blue));
}

TEST_CASE("a belief equally far from both rooms counts as confused", "[training][place]") {
  const std::vector<View> dark = {filled(0, 0, 0)}, light = {filled(255, 255, 255)};
  const std::vector<float> grey(haif::env::kViewBytes, 0.5f);  // exactly halfway
  CHECK(belief_confused(grey, dark, light));
  CHECK(belief_confused(grey, light, dark));
}

TEST_CASE("the rule refuses predictions that do not match the poses", "[training][place]") {
  const std::vector<View> one = {filled(1, 2, 3)};
  CHECK_THROWS_AS(belief_confused(std::vector<float>(10), one, one), haif::UsageError);
  CHECK_THROWS_AS(belief_confused(predicting(one), one, {}), haif::UsageError);
}

TEST_CASE("a confusion rate with no beliefs tested is null", "[training][place]") {
  haif::training::ConfusionCount none;
  CHECK(none.rate().is_null());
  haif::training::ConfusionCount some{4, 1};
  CHECK(some.rate().get<double>() == 0.25);
}
