#pragma once
// What every `haif train` run takes and returns, whichever model it trains.
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

namespace haif::training {

struct RunOptions {
  std::string data_dir;  // a collected dataset; the allocentric trainer generates places when empty
  std::string run_dir;
  bool resume = false;
  int threads = 1;
  bool progress = true;
};

struct RunResult {
  std::int64_t step = 0;
  double seconds = 0.0;  // of this invocation
  nlohmann::json last_validation;
};

// A `haif train <model>` invocation: the config file (empty = the defaults) and the flags that
// override its budget.
struct TrainRequest {
  std::string config_path;
  int steps = 0;          // 0: the config's
  double minutes = -1.0;  // < 0: the config's
  RunOptions run;
};

}  // namespace haif::training
