#pragma once
// The sweep part of `haif report SWEEP_DIR`: the table of finished runs (their ids in the first
// column), and for each swept key (a column with two or more values) success rate, steps over
// the oracle and mean coverage against its values: grouped bars for categories, lines with markers for numbers, a
// series per configuration of the other columns that vary, named by them. A training sweep's
// section is its validations' table, those figures for goal success and coverage, and each
// run's learning curves (validation goal success, coverage and return against updates).
#include <string>
#include <vector>

#include "haif/eval/gnuplot.hpp"

namespace haif::sweep {

bool is_sweep_dir(const std::string& dir);
// True for a training sweep (its runs train; the table is their validations, with curves).
bool is_training_sweep(const std::string& dir);
// The results folders of the finished runs, for the evaluation report's own sections.
std::vector<std::string> finished_run_dirs(const std::string& dir);
// An HTML fragment; FormatError when no run is finished.
std::string sweep_report_section(const std::string& dir, eval::Gnuplot& gp);

}  // namespace haif::sweep
