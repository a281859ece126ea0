#pragma once
// A training sweep's trainer (docs/SWEEPS.md, "Training sweeps"), as the sweep library sees it:
// the two functions it is handed. Set by tools/learning/sweep_train_rl.cpp where the RL trainer
// is built (LibTorch); left empty otherwise, and the sweep then refuses a training spec in one line.
#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include "haif/sweep/spec.hpp"

namespace haif::tools {

struct SweepTrainer {
  std::function<sweep::ResolvedAgent(const sweep::TrainSpec& train, const std::string& method, std::uint64_t seed)> resolve;
  std::function<nlohmann::json(const nlohmann::json& execution, const std::string& folder, bool progress)> run;
};

SweepTrainer& sweep_trainer();

}  // namespace haif::tools
