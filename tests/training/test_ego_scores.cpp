// The egocentric scores on predictors whose answers are known by construction.
#include <catch2/catch.hpp>

#include "haif/core/error.hpp"
#include "haif/training/ego_scores.hpp"

using haif::training::EgoScores;

namespace {

// Ten frames one step ahead, collisions at every third, each with copy-last error 0.02.
template <class Predict>
nlohmann::json score(Predict predict) {
  EgoScores scores(1);
  for (int f = 0; f < 10; ++f) {
    const bool collided = f % 3 == 0;
    const auto [predicted, mse] = predict(collided);
    scores.add(1, predicted, collided, mse, 0.02);
  }
  return scores.metrics();
}

}  // namespace

TEST_CASE("a perfect predictor scores balanced accuracy 1 and MSE ratio 0", "[training][scores]") {
  const auto m = score([](bool collided) { return std::make_pair(collided, 0.0); });
  CHECK(m["collision_balanced_accuracy_1"].get<double>() == 1.0);
  CHECK(m["collision_precision_1"].get<double>() == 1.0);
  CHECK(m["collision_recall_1"].get<double>() == 1.0);
  CHECK(m["collision_positives_1"].get<double>() == 4.0);
  CHECK(m["mse_ratio_1"].get<double>() == 0.0);
}

TEST_CASE("a constant predictor scores balanced accuracy 0.5", "[training][scores]") {
  const auto never = score([](bool) { return std::make_pair(false, 0.01); });
  CHECK(never["collision_balanced_accuracy_1"].get<double>() == 0.5);
  CHECK(never["collision_recall_1"].get<double>() == 0.0);
  CHECK(never["collision_precision_1"].is_null());  // it never predicts a collision
  const auto always = score([](bool) { return std::make_pair(true, 0.01); });
  CHECK(always["collision_balanced_accuracy_1"].get<double>() == 0.5);
  CHECK(always["collision_precision_1"].get<double>() == Approx(0.4));
}

TEST_CASE("copying the last frame scores an MSE ratio of 1, a wrong predictor balanced accuracy 0", "[training][scores]") {
  const auto copy = score([](bool collided) { return std::make_pair(collided, 0.02); });
  CHECK(copy["mse_ratio_1"].get<double>() == Approx(1.0));
  CHECK(copy["mse_1"].get<double>() == Approx(0.02));
  const auto wrong = score([](bool collided) { return std::make_pair(!collided, 0.04); });
  CHECK(wrong["collision_balanced_accuracy_1"].get<double>() == 0.0);
  CHECK(wrong["mse_ratio_1"].get<double>() == Approx(2.0));
}

TEST_CASE("rates with an empty denominator are null, not perfect", "[training][scores]") {
  EgoScores scores(2);
  scores.add(1, false, false, 0.01, 0.0);  // no collision, no prediction, a copy-last error of 0
  const auto m = scores.metrics();
  CHECK(m["collision_recall_1"].is_null());
  CHECK(m["collision_precision_1"].is_null());
  CHECK(m["collision_balanced_accuracy_1"].is_null());
  CHECK(m["mse_ratio_1"].is_null());
  CHECK(m["collision_positives_1"].get<double>() == 0.0);
  // Step 2 saw no frame at all.
  CHECK(m["mse_2"].is_null());
  CHECK_THROWS_AS(scores.add(3, false, false, 0.0, 0.0), haif::UsageError);
}
