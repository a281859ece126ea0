#pragma once
// The sweep's table: DIR/sweep.csv, one row per finished run in the plan's order, with its id,
// every label column and the suite's metrics (episodes, successes, success_rate, steps_median,
// steps_over_oracle_median, steps_over_oracle_mean, coverage_mean, localisation_mean; empty
// where a metric is null or absent). Nothing in it depends on the executor or the job count.
// Decision times are wall clock, so they go to DIR/sweep_timing.csv instead.
#include <string>

#include "haif/sweep/store.hpp"

namespace haif::sweep {

struct CollectResult {
  int runs = 0;
  int done = 0;
};

// The metrics of a finished run (its summary's one maze configuration).
nlohmann::json run_metrics(const std::string& dir, const std::string& id);

std::string sweep_csv(const std::string& dir, const SweepPlan& plan);
std::string sweep_timing_csv(const std::string& dir, const SweepPlan& plan);

// Writes both files atomically; rows only for runs that are done.
CollectResult collect(const std::string& dir);

}  // namespace haif::sweep
