#pragma once
// The report's robustness section (private to the report): for a suite run under perturbations
// (docs/ROBUSTNESS.md), success and steps over the oracle against the perturbation level, per
// agent and room layout, as a table and as figures.
#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "haif/eval/gnuplot.hpp"

namespace haif::eval {

// "" when no configuration of the suite's summary (agent -> config -> metrics) is perturbed.
// Configurations are "LAYOUT" (clean) or "LAYOUT~LEVEL-HASH" (config_label, suite.hpp).
std::string robustness_section(Gnuplot& gp, const nlohmann::json& summary, const std::map<std::string, int>& agent_index);

}  // namespace haif::eval
