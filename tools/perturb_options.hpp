#pragma once
// The --perturb flag of the commands that run episodes (haif run, haif eval): what the agent
// sees and its odometry, perturbed (docs/ROBUSTNESS.md).
#include <string>

#include <CLI/CLI.hpp>

#include "haif/perturb/perturb_spec.hpp"

namespace haif::tools {

struct PerturbFlag {
  std::string text;
  CLI::Option* option = nullptr;

  // No perturbation when the flag is absent; UsageError "--perturb: ..." for bad text.
  perturb::PerturbSpec spec() const;
};

void add_perturb_flag(CLI::App& app, PerturbFlag& flag);

}  // namespace haif::tools
