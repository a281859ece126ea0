// `haif report DIR... --out REPORT.html`: the evaluation report (agent/eval/report.hpp).
#include <cstdio>

#include "command_registry.hpp"
#include "haif/eval/report.hpp"

namespace haif::tools {
namespace {

void setup(CLI::App& app) {
  auto options = std::make_shared<eval::ReportOptions>();
  app.add_option("dirs", options->dirs, "results folders written by haif eval")->required();
  app.add_option("--out,-o", options->out, "HTML file to write")->capture_default_str();
  app.add_option("--trajectories", options->max_trajectories, "example trajectories to draw")->capture_default_str()->check(CLI::Range(0, 200));
  app.callback([options] {
    eval::build_report(*options);
    std::printf("report: %s\n", options->out.c_str());
  });
}

HAIF_REGISTER_COMMAND({{"report"}, "Build a self-contained HTML report (figures by gnuplot) from haif eval results folders", setup});

}  // namespace
}  // namespace haif::tools
