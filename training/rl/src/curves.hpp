#pragma once
// RUN/curves.csv: the learning curves of an RL run, one row per record of RUN/metrics.jsonl, for
// plotting without a JSON reader. Training rows carry the rollout's rates, validation rows the
// validation mazes' scores; a column a row does not have is empty.
#include <cstdint>
#include <string>

namespace haif::rl {

void write_curves(const std::string& metrics_path, const std::string& csv_path, std::int64_t frames_per_update);

}  // namespace haif::rl
