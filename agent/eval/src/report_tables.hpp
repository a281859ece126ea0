#pragma once
// The report's per-suite tables (private to the report), from a suite's summary
// (haif/eval/summary.hpp): success rates beside the paper's published ones, steps, failures.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "haif/eval/suite.hpp"

namespace haif::eval::tables {

// The suite's rules of success, as one sentence for the page.
const char* suite_definition(Suite suite);
// A rate as a whole percentage ("87 %"), a number to 4 significant digits; "&ndash;" for null.
std::string percent(const nlohmann::json& rate);
std::string number(const nlohmann::json& v);
// The configurations of `summary` by size (3x3 before 10x10), then "all".
std::vector<std::string> configs_of(const nlohmann::json& summary);

std::string success_table(Suite suite, const nlohmann::json& summary, const std::vector<std::string>& configs);
std::string steps_table(Suite suite, const nlohmann::json& summary, const std::vector<std::string>& configs);
std::string failure_table(const nlohmann::json& summary);
// The detour suite: per agent and map, the walks out of the start room into each path, all and
// after the block was seen, and the share of the latter into a path the block cuts.
std::string detour_table(const nlohmann::json& summary, const std::vector<std::string>& configs);

}  // namespace haif::eval::tables
