#include "train_loop.hpp"

#include <algorithm>
#include <fstream>

#include "haif/core/error.hpp"
#include "haif/core/progress.hpp"

namespace haif::training {
using Clock = std::chrono::steady_clock;

void append_metrics_line(const std::string& path, const nlohmann::json& record) {
  std::ofstream out(path, std::ios::app);
  if (!out) throw Error(path + ": cannot append");
  out << record.dump() << "\n";
}

void append_validation(const std::string& path, nlohmann::json& terms, std::int64_t step) {
  terms["step"] = step;
  terms["split"] = "validation";
  append_metrics_line(path, terms);
}

void run_training_loop(const LoopSchedule& schedule, std::int64_t& step, double& trained_seconds,
                       const std::function<nlohmann::json(std::int64_t)>& train_step, const std::function<void(std::int64_t)>& validate,
                       const std::function<void()>& checkpoint, bool checkpoint_exists) {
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
  }
  bar.finish();
  if (step != first || !checkpoint_exists) {
    validate(step);
    checkpoint();
  }
}

}  // namespace haif::training
