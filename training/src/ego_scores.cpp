#include "haif/training/ego_scores.hpp"

#include <string>

#include "haif/core/error.hpp"

namespace haif::training {
namespace {

nlohmann::json ratio(double numerator, double denominator) {
  return denominator > 0 ? nlohmann::json(numerator / denominator) : nlohmann::json();
}

}  // namespace

EgoScores::EgoScores(int horizon) {
  if (horizon < 1) throw UsageError("the horizon must be >= 1");
  per_step_.resize(static_cast<std::size_t>(horizon));
}

void EgoScores::add(int step, bool predicted_collision, bool collided, double mse, double copy_last_mse) {
  if (step < 1 || step > static_cast<int>(per_step_.size())) throw UsageError("step ahead out of range: " + std::to_string(step));
  Counts& n = per_step_[static_cast<std::size_t>(step - 1)];
  n.tp += predicted_collision && collided;
  n.fp += predicted_collision && !collided;
  n.tn += !predicted_collision && !collided;
  n.fn += !predicted_collision && collided;
  n.mse += mse;
  n.copy_last += copy_last_mse;
  n.frames += 1;
}

nlohmann::json EgoScores::metrics() const {
  nlohmann::json m = nlohmann::json::object();
  for (std::size_t k = 0; k < per_step_.size(); ++k) {
    const Counts& n = per_step_[k];
    const std::string s = std::to_string(k + 1);
    const nlohmann::json recall = ratio(n.tp, n.tp + n.fn), specificity = ratio(n.tn, n.tn + n.fp);
    m["collision_balanced_accuracy_" + s] =
        recall.is_null() || specificity.is_null() ? nlohmann::json() : nlohmann::json(0.5 * (recall.get<double>() + specificity.get<double>()));
    m["collision_precision_" + s] = ratio(n.tp, n.tp + n.fp);
    m["collision_recall_" + s] = recall;
    m["collision_positives_" + s] = n.tp + n.fn;
    m["mse_" + s] = ratio(n.mse, n.frames);
    m["mse_copy_last_" + s] = ratio(n.copy_last, n.frames);
    m["mse_ratio_" + s] = ratio(n.mse, n.copy_last);
  }
  return m;
}

}  // namespace haif::training
