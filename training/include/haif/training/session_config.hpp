#pragma once
// What both trainers' configs share (JSON section "train"): the budget, the optimiser and the
// loop's schedule. Each trainer's config adds its own keys and checks.
#include <cstdint>

#include <nlohmann/json.hpp>

#include "haif/core/config.hpp"
#include "haif/training/run_options.hpp"

namespace haif::training {

struct SessionConfig {
  int steps = 0;          // optimiser steps (the run stops at steps or minutes, first reached)
  double minutes = 0.0;   // wall-clock budget; 0 = none
  int batch = 32;
  double learning_rate = 1e-3;
  bool amsgrad = true;
  int validation_batches = 4;
  int validate_every = 250;
  int checkpoint_every = 250;
  int log_every = 25;
  std::uint64_t seed = 0;

  SessionConfig(int default_steps, int default_checkpoint_every) : steps(default_steps), checkpoint_every(default_checkpoint_every) {}

  // The request's --steps and --minutes, where given.
  void apply_budget(const TrainRequest& request);

 protected:
  void validate_session() const;
  void read_session(ConfigReader& reader);
  void write_session(nlohmann::json& out) const;
};

}  // namespace haif::training
