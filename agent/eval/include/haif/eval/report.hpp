#pragma once
// `haif report`: one self-contained HTML page (figures embedded as PNG data URIs) from one or
// more results folders of `haif eval`: success-rate tables with the paper's published figures
// beside ours, coverage-vs-steps curves, distributions of steps relative to the oracle, failures
// by cause, example trajectories on the maze, and for episodes whose steps.jsonl carries the
// haif agent's diagnostics, its information gain per step and place probabilities over time;
// optionally episode videos.
#include <functional>
#include <string>
#include <vector>

#include "haif/eval/gnuplot.hpp"

namespace haif::eval {

struct ReportOptions {
  std::vector<std::string> dirs;
  std::string out = "report.html";
  int max_trajectories = 8;  // example trajectories drawn (from the steps files found)
  // Video files (`haif run`'s episode.mp4, ...) embedded in the page, playable where it is opened.
  std::vector<std::string> videos;
  // HTML placed before the suites' sections, drawn with the report's gnuplot (a sweep's table
  // and figures, haif/sweep/sweep_report.hpp).
  std::function<std::string(Gnuplot&)> lead_section;
};

// Throws FormatError for a folder without episodes or a file that is no video, Error when
// gnuplot is missing or fails.
// The page is written atomically.
void build_report(const ReportOptions& options);

}  // namespace haif::eval
