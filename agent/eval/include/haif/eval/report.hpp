#pragma once
// `haif report`: one self-contained HTML page (figures embedded as PNG data URIs) from one or
// more results folders of `haif eval`: success-rate tables with the paper's published figures
// beside ours, coverage-vs-steps curves, distributions of steps relative to the oracle, failures
// by cause, example trajectories on the maze, and for episodes whose steps.jsonl carries the
// haif agent's diagnostics, its information gain per step and place probabilities over time.
#include <functional>
#include <string>
#include <vector>

#include "haif/eval/gnuplot.hpp"

namespace haif::eval {

struct ReportOptions {
  std::vector<std::string> dirs;
  std::string out = "report.html";
  int max_trajectories = 8;  // example trajectories drawn (from the steps files found)
  // HTML placed before the suites' sections, drawn with the report's gnuplot (a sweep's table
  // and figures, haif/sweep/sweep_report.hpp).
  std::function<std::string(Gnuplot&)> lead_section;
};

// Throws FormatError for a folder without episodes, Error when gnuplot is missing or fails.
// The page is written atomically.
void build_report(const ReportOptions& options);

}  // namespace haif::eval
