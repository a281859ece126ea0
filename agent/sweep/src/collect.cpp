#include "haif/sweep/collect.hpp"

#include <filesystem>

#include "haif/core/config.hpp"
#include "haif/core/error.hpp"
#include "haif/core/files.hpp"

namespace haif::sweep {
namespace {

const char* const kMetrics[] = {"episodes",      "successes",          "success_rate",
                                "steps_median",  "steps_over_oracle_median", "steps_over_oracle_mean",
                                "coverage_mean", "localisation_mean"};
const char* const kTiming[] = {"decision_ms_median", "decision_ms_p95"};
// A training run's summary: its last validation (greedy episodes on validation mazes).
const char* const kTrainingMetrics[] = {"updates", "frames", "frames_per_s", "episodes", "goal_success", "return", "steps", "coverage", "explored_90"};

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (const char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

std::string number(const nlohmann::json& metrics, const char* key) {
  if (!metrics.is_object() || !metrics.contains(key) || metrics[key].is_null()) return "";
  return metrics[key].dump();
}

// The metrics of a run's only agent and maze configuration in one of its summary files.
nlohmann::json configuration_entry(const std::string& path) {
  const nlohmann::json file = load_json_file(path);
  if (!file.is_object() || file.size() != 1) throw FormatError(path + ": expected the summary of one agent");
  for (const auto& item : file.begin()->items()) {
    if (item.key() != "all") return item.value();
  }
  throw FormatError(path + ": no maze configuration in the summary");
}

std::string header(const SweepPlan& plan, const char* const* metrics, std::size_t count) {
  std::string line = "id";
  for (const auto& column : plan.columns) line += "," + csv_field(column);
  for (std::size_t i = 0; i < count; ++i) line += std::string(",") + metrics[i];
  return line + "\n";
}

std::string labels(const Run& run) {
  std::string line = run.id;
  for (const auto& [column, value] : run.labels) line += "," + csv_field(value);
  return line;
}

}  // namespace

nlohmann::json run_metrics(const std::string& dir, const std::string& id) { return configuration_entry(run_dir(dir, id) + "/summary.json"); }

std::string sweep_csv(const std::string& dir, const SweepPlan& plan) {
  const bool training = is_training_plan(plan);
  const char* const* keys = training ? kTrainingMetrics : kMetrics;
  const std::size_t count = training ? std::size(kTrainingMetrics) : std::size(kMetrics);
  std::string csv = header(plan, keys, count);
  for (const auto& run : plan.runs) {
    if (local_state(dir, run.id) != RunState::Done) continue;
    const nlohmann::json metrics = run_metrics(dir, run.id);
    std::string line = labels(run);
    for (std::size_t i = 0; i < count; ++i) line += "," + number(metrics, keys[i]);
    csv += line + "\n";
  }
  return csv;
}

std::string sweep_timing_csv(const std::string& dir, const SweepPlan& plan) {
  std::string csv = header(plan, kTiming, std::size(kTiming));
  for (const auto& run : plan.runs) {
    const std::string path = run_dir(dir, run.id) + "/timing.json";
    if (local_state(dir, run.id) != RunState::Done || !std::filesystem::exists(path)) continue;
    const nlohmann::json timing = configuration_entry(path);
    std::string line = labels(run);
    for (const char* key : kTiming) line += "," + number(timing, key);
    csv += line + "\n";
  }
  return csv;
}

CollectResult collect(const std::string& dir) {
  const SweepPlan plan = read_plan(dir);
  CollectResult result;
  result.runs = static_cast<int>(plan.runs.size());
  for (const auto& run : plan.runs) result.done += local_state(dir, run.id) == RunState::Done ? 1 : 0;
  write_file_atomic(dir + "/sweep.csv", sweep_csv(dir, plan));
  write_file_atomic(dir + "/sweep_timing.csv", sweep_timing_csv(dir, plan));
  return result;
}

}  // namespace haif::sweep
