#include "haif/sweep/store.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <filesystem>

#include "haif/core/config.hpp"
#include "haif/core/error.hpp"
#include "haif/core/files.hpp"

namespace haif::sweep {

const char* state_name(RunState state) {
  switch (state) {
    case RunState::Pending: return "pending";
    case RunState::Running: return "running";
    case RunState::Done: return "done";
    case RunState::Failed: return "failed";
  }
  return "?";
}

std::string run_dir(const std::string& dir, const std::string& id) { return dir + "/runs/" + id; }

void write_plan(const std::string& dir, const SweepPlan& plan) {
  ensure_directory(dir + "/runs");
  nlohmann::json ids = nlohmann::json::array();
  for (const auto& run : plan.runs) {
    ids.push_back(run.id);
    const std::string folder = run_dir(dir, run.id);
    ensure_directory(folder);
    const std::string text = run_to_json(run).dump(2) + "\n";
    const std::string path = folder + "/run.json";
    if (!std::filesystem::exists(path) || read_file(path) != text) write_file_atomic(path, text);
  }
  const nlohmann::json sweep = {{"format", 1}, {"spec", plan.spec}, {"columns", plan.columns}, {"runs", ids}};
  write_file_atomic(dir + "/sweep.json", sweep.dump(2) + "\n");
}

SweepPlan read_plan(const std::string& dir) {
  const std::string path = dir + "/sweep.json";
  if (!std::filesystem::is_regular_file(path)) throw FormatError(dir + ": not a sweep folder (no sweep.json; `haif sweep run SPEC --out " + dir + "` makes one)");
  const nlohmann::json sweep = load_json_file(path);
  SweepPlan plan;
  try {
    plan.spec = sweep.at("spec");
    plan.columns = sweep.at("columns").get<std::vector<std::string>>();
    for (const auto& id : sweep.at("runs")) {
      const std::string run_path = run_dir(dir, id.get<std::string>()) + "/run.json";
      plan.runs.push_back(run_from_json(load_json_file(run_path), run_path));
    }
  } catch (const nlohmann::json::exception&) {
    throw FormatError(path + ": not a sweep file of haif");
  }
  return plan;
}

bool is_training_plan(const SweepPlan& plan) { return !plan.runs.empty() && is_training_run(plan.runs.front()); }

RunState local_state(const std::string& dir, const std::string& id) {
  const std::string folder = run_dir(dir, id);
  if (std::filesystem::exists(folder + "/summary.json")) return RunState::Done;
  if (std::filesystem::exists(folder + "/lock")) {
    const int fd = ::open((folder + "/lock").c_str(), O_RDONLY | O_CLOEXEC);
    if (fd >= 0) {
      const bool held = ::flock(fd, LOCK_SH | LOCK_NB) != 0;
      ::close(fd);
      if (held) return RunState::Running;
    }
  }
  if (std::filesystem::exists(folder + "/failed.txt")) return RunState::Failed;
  return RunState::Pending;
}

std::string failure_message(const std::string& dir, const std::string& id) {
  const std::string path = run_dir(dir, id) + "/failed.txt";
  if (!std::filesystem::exists(path)) return "";
  std::string text = read_file(path);
  while (!text.empty() && text.back() == '\n') text.pop_back();
  return text;
}

RunLock::RunLock(const std::string& dir, const std::string& id) {
  const std::string path = run_dir(dir, id) + "/lock";
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) throw Error(path + ": cannot create the run's lock file");
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    ::close(fd);
    return;
  }
  fd_ = fd;
}

RunLock::~RunLock() {
  if (fd_ >= 0) ::close(fd_);
}

}  // namespace haif::sweep
