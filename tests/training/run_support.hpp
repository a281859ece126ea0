#pragma once
// What the trainer suites share: the options of a test run.
#include <string>

#include "haif/training/run_options.hpp"

namespace haif::test {

// One thread, no progress bar; `data` a dataset folder, or "" where the trainer generates its data.
inline training::RunOptions quiet_run_options(const std::string& run, bool resume, const std::string& data = "") {
  training::RunOptions o;
  o.data_dir = data;
  o.run_dir = run;
  o.resume = resume;
  o.threads = 1;
  o.progress = false;
  return o;
}

}  // namespace haif::test
