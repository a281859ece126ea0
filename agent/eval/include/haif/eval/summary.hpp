#pragma once
// The paper's metrics over a run's episodes: summary.json keyed agent -> configuration ("4x5",
// and "all" over every configuration) -> metric, and the same scalars as summary.csv.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "haif/eval/suite.hpp"

namespace haif::eval {

// Metrics: suite, episodes, successes, success_rate, steps_median, steps_mean (successful
// episodes), oracle_steps_median, steps_over_oracle_median, steps_over_oracle_mean,
// coverage_mean, all_rooms_entered_rate, failures {budget, error, wrong_goal, gave_up}, and for
// the exploration suite steps_to_90_median and coverage_curve {stride, mean, std}. Medians and
// means of nothing are null. `episodes` must be sorted by key (read_episodes does).
nlohmann::json summarise(const std::vector<nlohmann::json>& episodes, Suite suite);

// Decision times (wall clock, so not reproducible; kept out of the summary): agent ->
// configuration -> {episodes, decision_ms_median, decision_ms_p95}, medians over episodes of each
// episode's median and 95th percentile. DIR/timing.json.
nlohmann::json timing_summary(const std::vector<nlohmann::json>& episodes);

// The scalar metrics as CSV, one row per (agent, configuration).
std::string summary_csv(const nlohmann::json& summary);

// DIR/summary.json and DIR/summary.csv, atomically.
void write_summary(const std::string& dir, const nlohmann::json& summary);

}  // namespace haif::eval
