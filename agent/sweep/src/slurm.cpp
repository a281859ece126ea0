#include "haif/sweep/slurm.hpp"

#include <filesystem>
#include <sstream>

#include "haif/core/config.hpp"
#include "haif/core/error.hpp"
#include "haif/core/files.hpp"
#include "haif/core/process.hpp"

namespace haif::sweep {
namespace {

std::string shell_quote(const std::string& text) {
  std::string out = "'";
  for (const char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string jobs_file(const std::string& dir) { return dir + "/slurm/jobs.jsonl"; }

std::vector<nlohmann::json> submissions(const std::string& dir) {
  std::vector<nlohmann::json> out;
  const std::string path = jobs_file(dir);
  if (!std::filesystem::exists(path)) return out;
  std::istringstream lines(read_file(path));
  std::string line;
  while (std::getline(lines, line)) {
    if (line.empty()) continue;
    try {
      out.push_back(nlohmann::json::parse(line));
    } catch (const nlohmann::json::exception&) {
      throw FormatError(path + ": a line is not JSON");
    }
  }
  return out;
}

// Slurm option values go on #SBATCH lines: a newline would end the directive and start a
// shell command.
void require_single_line(const std::string& value, const std::string& flag) {
  if (value.find_first_of("\n\r") != std::string::npos) throw UsageError(flag + ": must be one line");
}

// The array indices of an squeue task field: "3", or "[2-5,7%2]" for tasks not started yet
// (listed as one line; "%2" caps how many run at once). Empty for anything else.
std::vector<int> task_indices(const std::string& task) {
  std::vector<int> indices;
  try {
    if (task.empty() || task.front() != '[') return {std::stoi(task)};
    std::istringstream parts(task.substr(1, task.find_first_of("%]") - 1));
    std::string part;
    while (std::getline(parts, part, ',')) {
      const auto dash = part.find('-');
      const int first = std::stoi(part.substr(0, dash));
      const int last = dash == std::string::npos ? first : std::stoi(part.substr(dash + 1));
      for (int i = first; i <= last; ++i) indices.push_back(i);
    }
  } catch (const std::exception&) {
    return {};
  }
  return indices;
}

}  // namespace

std::vector<std::vector<std::string>> chunk_runs(const std::vector<std::string>& ids, int runs_per_task) {
  if (runs_per_task < 1) throw UsageError("--runs-per-task must be at least 1");
  std::vector<std::vector<std::string>> chunks;
  for (std::size_t i = 0; i < ids.size(); i += static_cast<std::size_t>(runs_per_task)) {
    chunks.emplace_back(ids.begin() + static_cast<long>(i), ids.begin() + static_cast<long>(std::min(ids.size(), i + static_cast<std::size_t>(runs_per_task))));
  }
  return chunks;
}

std::string sbatch_script(const std::string& dir, const std::string& submit_folder, int tasks, const SlurmOptions& o) {
  std::string s = "#!/bin/bash\n";
  s += "# Written by `haif sweep run --executor slurm`: task i runs chunk i of plan.json, each run\n";
  s += "# resumable and writing only its own folder under runs/.\n";
  s += "#SBATCH --job-name=haif-sweep\n";
  s += "#SBATCH --array=0-" + std::to_string(tasks - 1) + "\n";
  s += "#SBATCH --cpus-per-task=" + std::to_string(o.cpus_per_task) + "\n";
  s += "#SBATCH --output=" + submit_folder + "/task-%a.log\n";
  if (!o.partition.empty()) s += "#SBATCH --partition=" + o.partition + "\n";
  if (!o.time.empty()) s += "#SBATCH --time=" + o.time + "\n";
  if (!o.mem.empty()) s += "#SBATCH --mem=" + o.mem + "\n";
  for (const auto& extra : o.extra) s += "#SBATCH " + extra + "\n";
  s += "cd " + shell_quote(o.working_dir) + "\n";
  s += "exec " + shell_quote(o.haif_binary) + " sweep task " + shell_quote(dir) + " --plan " + shell_quote(submit_folder + "/plan.json") +
       " --index \"$SLURM_ARRAY_TASK_ID\" --jobs \"${SLURM_CPUS_PER_TASK:-1}\"\n";
  return s;
}

Submission submit_array(const std::string& dir, const std::vector<std::string>& pending_ids, const SlurmOptions& options, bool dry_run) {
  if (options.cpus_per_task < 1) throw UsageError("--cpus-per-task must be at least 1");
  for (const auto& [value, flag] : {std::pair{options.partition, "--partition"}, std::pair{options.time, "--time"}, std::pair{options.mem, "--mem"}}) {
    require_single_line(value, flag);
  }
  for (const auto& extra : options.extra) {
    require_single_line(extra, "--sbatch");
    if (extra.rfind("-", 0) != 0) throw UsageError("--sbatch: '" + extra + "' is not an sbatch option (they start with '-')");
  }
  const auto chunks = chunk_runs(pending_ids, options.runs_per_task);
  Submission submission;
  submission.tasks = static_cast<int>(chunks.size());
  if (chunks.empty()) return submission;

  int n = 1;
  while (std::filesystem::exists(dir + "/slurm/submit-" + std::to_string(n))) ++n;
  submission.folder = dir + "/slurm/submit-" + std::to_string(n);
  submission.script = sbatch_script(dir, submission.folder, submission.tasks, options);
  if (dry_run) return submission;

  ensure_directory(submission.folder);
  write_file_atomic(submission.folder + "/plan.json", nlohmann::json({{"tasks", chunks}}).dump(1) + "\n");
  const std::string script_path = submission.folder + "/array.sbatch";
  write_file_atomic(script_path, submission.script);
  const CommandOutput out = run_shell("sbatch --parsable " + shell_quote(script_path) + " 2>&1");
  std::string reply = out.output;
  while (!reply.empty() && (reply.back() == '\n' || reply.back() == '\r')) reply.pop_back();
  if (out.exit_code != 0) {
    const auto newline = reply.find('\n');
    throw Error("sbatch refused the array: " + (reply.empty() ? std::string("no output (is Slurm installed and SLURM_CONF set?)") : reply.substr(0, newline)));
  }
  // --parsable prints "JOBID" or "JOBID;CLUSTER" (after any warnings, on the last line).
  const auto last = reply.rfind('\n');
  std::string job = last == std::string::npos ? reply : reply.substr(last + 1);
  job = job.substr(0, job.find(';'));
  if (job.empty() || job.find_first_not_of("0123456789") != std::string::npos) throw Error("sbatch answered '" + reply + "', not a job id");
  submission.job_id = job;
  std::string lines = std::filesystem::exists(jobs_file(dir)) ? read_file(jobs_file(dir)) : "";
  lines += nlohmann::json({{"job", job}, {"folder", submission.folder}, {"tasks", submission.tasks}}).dump() + "\n";
  write_file_atomic(jobs_file(dir), lines);
  return submission;
}

bool has_submissions(const std::string& dir) { return !submissions(dir).empty(); }

std::vector<std::string> task_runs(const std::string& plan_path, int index) {
  const nlohmann::json plan = load_json_file(plan_path);
  if (!plan.is_object() || !plan.contains("tasks") || !plan["tasks"].is_array()) throw FormatError(plan_path + ": not a submission plan");
  const auto& tasks = plan["tasks"];
  if (index < 0 || static_cast<std::size_t>(index) >= tasks.size()) {
    throw UsageError("--index " + std::to_string(index) + ": the plan has tasks 0.." + std::to_string(static_cast<int>(tasks.size()) - 1));
  }
  return tasks[static_cast<std::size_t>(index)].get<std::vector<std::string>>();
}

QueueView queued_runs(const std::string& dir) {
  QueueView view;
  const auto subs = submissions(dir);
  if (subs.empty()) {
    view.available = true;
    return view;
  }
  std::string ids;
  std::map<std::string, std::string> folder_of;
  for (const auto& s : subs) {
    const std::string job = s.at("job").get<std::string>();
    ids += (ids.empty() ? "" : ",") + job;
    folder_of[job] = s.at("folder").get<std::string>();
  }
  // -r lists each array task on its own line ("JOB_TASK STATE"); finished jobs are not listed.
  const CommandOutput out = run_shell("squeue -h -r -j " + ids + " -o '%i %T' 2>&1");
  if (out.exit_code != 0) {
    // squeue rejects ids it has forgotten ("Invalid job id specified"): none is queued.
    view.available = out.output.find("Invalid job id") != std::string::npos;
    return view;
  }
  view.available = true;
  std::istringstream lines(out.output);
  std::string id, state;
  while (lines >> id >> state) {
    const auto underscore = id.find('_');
    if (underscore == std::string::npos) continue;
    const std::string job = id.substr(0, underscore);
    const std::string task = id.substr(underscore + 1);
    const auto folder = folder_of.find(job);
    if (folder == folder_of.end()) continue;
    // A pending array is listed as one line "JOB_[2-5]" until its tasks start.
    const std::vector<int> indices = task_indices(task);
    const std::string plan = folder->second + "/plan.json";
    for (const int i : indices) {
      try {
        for (const auto& run : task_runs(plan, i)) view.runs[run] = state;
      } catch (const Error&) {
        // A task index the plan does not have is not ours to report.
      }
    }
  }
  return view;
}

}  // namespace haif::sweep
