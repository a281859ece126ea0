// `haif report DIR... --out REPORT.html`: the evaluation report (agent/eval/report.hpp). A sweep
// folder stands for its finished runs, and adds the sweep's table and one figure per swept key.
#include <cstdio>

#include "command_registry.hpp"
#include "haif/core/error.hpp"
#include "haif/eval/report.hpp"
#include "haif/sweep/sweep_report.hpp"

namespace haif::tools {
namespace cmd_report {

void run_report(const eval::ReportOptions& given) {
  eval::ReportOptions options = given;
  options.dirs.clear();
  std::vector<std::string> sweeps;
  for (const auto& dir : given.dirs) {
    if (!sweep::is_sweep_dir(dir)) {
      options.dirs.push_back(dir);
      continue;
    }
    sweeps.push_back(dir);
    const auto runs = sweep::finished_run_dirs(dir);
    if (runs.empty() && !sweep::is_training_sweep(dir)) throw FormatError(dir + ": no run of the sweep has finished (haif sweep status " + dir + ")");
    options.dirs.insert(options.dirs.end(), runs.begin(), runs.end());
  }
  if (!sweeps.empty()) {
    options.lead_section = [sweeps](eval::Gnuplot& gp) {
      std::string html;
      for (const auto& dir : sweeps) html += sweep::sweep_report_section(dir, gp);
      return html;
    };
  }
  eval::build_report(options);
  std::printf("report: %s\n", options.out.c_str());
}

void setup(CLI::App& app) {
  auto options = std::make_shared<eval::ReportOptions>();
  app.add_option("dirs", options->dirs, "results folders written by haif eval, or sweep folders of haif sweep")->required();
  app.add_option("--out,-o", options->out, "HTML file to write")->capture_default_str();
  app.add_option("--video", options->videos, "embed a video file (haif run's episode.mp4); repeat for more")->check(CLI::ExistingFile);
  app.add_option("--trajectories", options->max_trajectories, "example trajectories to draw")->capture_default_str()->check(CLI::Range(0, 200));
  app.callback([options] { run_report(*options); });
}

HAIF_REGISTER_COMMAND({{"report"}, "Build a self-contained HTML report (figures by gnuplot) from haif eval results folders or sweeps", setup});

}  // namespace cmd_report
}  // namespace haif::tools
