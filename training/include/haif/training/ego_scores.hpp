#pragma once
// Scores of the egocentric model's predictions, per step ahead: collision confusion counts and
// image errors against copying the last real frame. A rate whose denominator is empty is null
// (a test set without collisions says nothing about recall), never a perfect 1 or 0.
#include <vector>

#include <nlohmann/json.hpp>

namespace haif::training {

class EgoScores {
 public:
  explicit EgoScores(int horizon);
  // One imagined frame `step` steps ahead (1..horizon): the predicted and the real collision,
  // and the mean squared errors of the prediction and of the last real frame against the truth.
  void add(int step, bool predicted_collision, bool collided, double mse, double copy_last_mse);
  // collision_balanced_accuracy_k, collision_precision_k, collision_recall_k, collision_positives_k,
  // mse_k, mse_copy_last_k, mse_ratio_k for k = 1..horizon.
  nlohmann::json metrics() const;

 private:
  struct Counts {
    double tp = 0, fp = 0, tn = 0, fn = 0;
    double mse = 0, copy_last = 0, frames = 0;
  };
  std::vector<Counts> per_step_;
};

}  // namespace haif::training
