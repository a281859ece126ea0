#pragma once
// What each checkpoint of a sweep's checkpoint axis measured on its own held-out data, read from
// the model cards beside its weights (`haif export` writes NAME.json beside NAME.pt), so that the
// report can draw the agent's figures against the models' quality rather than against names.
#include <map>
#include <optional>
#include <string>

#include "haif/sweep/store.hpp"

namespace haif::sweep {

struct ModelQuality {
  std::string weights;           // the file the runs loaded
  std::optional<double> error;   // the headline error; empty when the card is absent or unreadable
  long long step = -1;           // optimizer steps the weights were trained for (-1: unknown)
  std::string problem;           // why `error` is empty ("" when it is set)
};

struct CheckpointQuality {
  // The egocentric model's 5-step open-loop image MSE over that of repeating the last frame
  // (`mse_ratio_5`): below 1, the model predicts better than "nothing changes".
  ModelQuality ego;
  // The place model's MSE on views of unvisited poses after 3 context views, averaged over the
  // card's room widths (`mse_unvisited_after_3`): how well it imagines unseen parts of a room.
  ModelQuality allo;
};

inline constexpr const char* kEgoQualityName = "ego open-loop MSE ratio (5 steps)";
inline constexpr const char* kAlloQualityName = "place model MSE, unseen views (3 in context)";

// Checkpoint name -> its quality, for every finished or planned run with a checkpoint label.
// A card that does not match its weights' bytes is not trusted (`problem` says so).
std::map<std::string, CheckpointQuality> checkpoint_qualities(const SweepPlan& plan);

}  // namespace haif::sweep
