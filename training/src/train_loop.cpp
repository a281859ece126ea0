#include "train_loop.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "haif/core/error.hpp"
#include "haif/core/files.hpp"
#include "haif/core/progress.hpp"
#include "haif/core/stop.hpp"

namespace haif::training {
using Clock = std::chrono::steady_clock;

RunFolderClaim::RunFolderClaim(std::string run_dir, bool resume) : run_dir_(std::move(run_dir)), resume_(resume) {
  if (std::filesystem::is_directory(run_dir_)) lock_.emplace(run_dir_);
  if (!resume_ && std::filesystem::exists(run_dir_ + "/checkpoint.pt")) {
    throw UsageError(run_dir_ + " already holds a run; pass --resume to continue it, or choose a new --out");
  }
}

void RunFolderClaim::take(std::int64_t step) {
  if (!lock_) lock_.emplace(run_dir_);
  remove_stale_temporaries(run_dir_, false);
  if (resume_) {
    keep_metrics_through(run_dir_ + "/metrics.jsonl", step);
  } else {
    // Checked again under the lock: another process may have started this run meanwhile.
    if (std::filesystem::exists(run_dir_ + "/checkpoint.pt")) throw UsageError(run_dir_ + " already holds a run; pass --resume to continue it");
    std::filesystem::remove(run_dir_ + "/metrics.jsonl");
  }
}

void append_metrics_line(const std::string& path, const nlohmann::json& record) {
  std::ofstream out(path, std::ios::app);
  if (!out) throw Error(path + ": cannot append");
  out << record.dump() << "\n";
  out.flush();
  if (!out) throw Error(path + ": cannot append: " + std::strerror(errno));
}

void keep_metrics_through(const std::string& path, std::int64_t step, int validations_at_step) {
  if (!std::filesystem::exists(path)) return;
  const std::string text = read_file(path);
  std::string kept;
  std::size_t begin = 0;
  while (begin < text.size()) {
    const std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) break;  // a line torn by a kill
    const std::string line = text.substr(begin, end - begin);
    begin = end + 1;
    const nlohmann::json record = nlohmann::json::parse(line, nullptr, false);
    if (!record.is_object() || !record.contains("step") || !record["step"].is_number_integer() || record["step"].get<std::int64_t>() > step) continue;
    if (validations_at_step >= 0 && record["step"].get<std::int64_t>() == step && record.value("split", "") == "validation" && validations_at_step-- == 0) continue;
    kept += line + "\n";
  }
  if (kept != text) write_file_atomic(path, kept);
}

void append_validation(const std::string& path, nlohmann::json& terms, std::int64_t step) {
  terms["step"] = step;
  terms["split"] = "validation";
  append_metrics_line(path, terms);
}

void run_training_loop(const LoopSchedule& schedule, std::int64_t& step, double& trained_seconds,
                       const std::function<nlohmann::json(std::int64_t)>& train_step, const std::function<void(std::int64_t)>& validate,
                       const std::function<void()>& checkpoint, bool checkpoint_exists, bool closed) {
  const std::int64_t first = step;
  ProgressBar bar(schedule.label, static_cast<std::uint64_t>(std::max<std::int64_t>(schedule.steps - step, 0)), schedule.progress);
  auto last_log = Clock::now();
  std::int64_t rows_since_log = 0;
  nlohmann::json running = nlohmann::json::object();
  while (step < schedule.steps) {
    if (schedule.minutes > 0.0 && trained_seconds >= schedule.minutes * 60.0) break;
    const auto step_start = Clock::now();
    const nlohmann::json terms = train_step(step);
    ++step;
    rows_since_log += schedule.rows_per_step;
    trained_seconds += std::chrono::duration<double>(Clock::now() - step_start).count();
    for (const auto& [key, value] : terms.items()) running[key] = running.value(key, 0.0) + value.get<double>();
    bar.advance();
    if (step % schedule.log_every == 0 || step == schedule.steps) {
      const double elapsed = std::chrono::duration<double>(Clock::now() - last_log).count();
      const auto count = static_cast<double>(step % schedule.log_every == 0 ? schedule.log_every : step % schedule.log_every);
      nlohmann::json record = {{"step", step}, {"split", "training"}, {"seconds", trained_seconds},
                               {schedule.rate_key, static_cast<double>(rows_since_log) / std::max(elapsed, 1e-9)}};
      for (const auto& [key, value] : running.items()) record[key] = value.get<double>() / count;
      append_metrics_line(schedule.metrics_path, record);
      running = nlohmann::json::object();
      rows_since_log = 0;
      last_log = Clock::now();
    }
    if (step % schedule.validate_every == 0) validate(step);
    if (step % schedule.checkpoint_every == 0) checkpoint();
    // Stopping where a training record was just written: the resumed run averages the same steps
    // into its records as the uninterrupted one. A stop at the last step just finishes.
    if (stop_requested() && step % schedule.log_every == 0 && step < schedule.steps) {
      bar.finish();
      checkpoint();
      const std::string run_dir = std::filesystem::path(schedule.metrics_path).parent_path().string();
      throw Stopped(stop_signal(), "step " + std::to_string(step) + " of " + std::to_string(schedule.steps) + " checkpointed in " + run_dir +
                                       "/checkpoint.pt; continue with `haif " + schedule.label + " --resume " + run_dir + "` (and the same --data)");
    }
  }
  bar.finish();
  if (step == first && checkpoint_exists && !closed) {
    // Killed after the last step's checkpoint but before final.pt: the closing validation runs
    // again, so one it may have written already goes (the in-loop one, if scheduled, stays).
    keep_metrics_through(schedule.metrics_path, step, step % schedule.validate_every == 0 ? 1 : 0);
  }
  if (step != first || !checkpoint_exists || !closed) {
    validate(step);
    checkpoint();
  }
}

}  // namespace haif::training
