// `haif bench agent`: the haif agent's decision time and memory on one thread. Exploration
// episodes on validation mazes (seeds below 100000) of 3x3, 4x5 and 6x6 rooms; every act() is
// timed; peak RSS is the process's high-water mark after all of them.
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "../agent_options.hpp"
#include "../command_registry.hpp"
#include "haif/core/error.hpp"
#include "haif/env/maze_config.hpp"
#include "haif/eval/episode.hpp"

namespace haif::tools {
namespace cmd_bench_agent {

struct BenchOptions {
  int episodes = 2;
  std::uint64_t first_seed = 99000;
  std::vector<std::string> rooms = {"3x3", "4x5", "6x6"};
  bool json = false;
  HaifAgentFlags haif;
};

class TimedAgent : public agent::Agent {
 public:
  TimedAgent(std::unique_ptr<agent::Agent> inner, std::vector<double>* ms) : inner_(std::move(inner)), ms_(ms) {}
  std::string name() const override { return inner_->name(); }
  void begin_episode(const agent::TaskInfo& t, const env::Observation& o) override { inner_->begin_episode(t, o); }
  void change_task(const agent::TaskInfo& t, const env::Observation& o) override { inner_->change_task(t, o); }
  agent::StepOutput act(const env::Observation& o) override {
    const auto start = std::chrono::steady_clock::now();
    agent::StepOutput out = inner_->act(o);
    ms_->push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    return out;
  }

 private:
  std::unique_ptr<agent::Agent> inner_;
  std::vector<double>* ms_;
};

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

void run(const BenchOptions& o) {
  const nlohmann::json options = o.haif.resolve();
  set_model_threads(1);
  const agent::AgentFactory agents = make_agent_factory();
  nlohmann::json result = {{"threads", 1}, {"episodes_per_layout", o.episodes}, {"first_seed", o.first_seed}};
  for (const std::string& layout : o.rooms) {
    std::vector<double> ms;
    agent::AgentFactory timed;
    timed.add("haif", "timed", false, [&](const agent::AgentContext& c) { return std::make_unique<TimedAgent>(agents.create("haif", c), &ms); });
    int successes = 0;
    const auto start = std::chrono::steady_clock::now();
    for (int e = 0; e < o.episodes; ++e) {
      eval::EpisodeSpec spec;
      spec.agent = "haif";
      spec.suite = eval::Suite::Exploration;
      env::parse_room_layout(layout, spec.maze.config.rooms_rows, spec.maze.config.rooms_cols);
      spec.maze.config.validate();
      spec.maze.label = spec.maze.config.label();
      spec.seed = o.first_seed + static_cast<std::uint64_t>(e);
      spec.agent_options = options;
      const eval::EpisodeOutcome outcome = eval::run_episode(spec, timed);
      if (outcome.result.contains("error")) throw Error("bench agent: episode failed: " + outcome.result["error"].get<std::string>());
      if (outcome.result.value("success", false)) ++successes;
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    result["layouts"][layout] = {{"decisions", ms.size()},
                                 {"decision_ms_median", std::round(percentile(ms, 0.5) * 100) / 100},
                                 {"decision_ms_p95", std::round(percentile(ms, 0.95) * 100) / 100},
                                 {"successes", successes},
                                 {"seconds", std::round(seconds * 10) / 10}};
  }
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  result["peak_rss_mb"] = std::round(usage.ru_maxrss / 1024.0 * 10) / 10;  // ru_maxrss is in KiB on Linux
  if (result["layouts"].contains("3x3") && result["layouts"].contains("6x6")) {
    result["median_6x6_over_3x3"] = std::round(result["layouts"]["6x6"]["decision_ms_median"].get<double>() /
                                               result["layouts"]["3x3"]["decision_ms_median"].get<double>() * 1000) / 1000;
  }
  if (o.json) {
    std::printf("%s\n", result.dump().c_str());
    return;
  }
  std::printf("haif agent, one LibTorch thread, %d exploration episodes per layout from seed %llu\n", o.episodes,
              static_cast<unsigned long long>(o.first_seed));
  for (const auto& [layout, r] : result["layouts"].items()) {
    std::printf("  %-4s  decisions %6d  median %6.2f ms  p95 %6.2f ms  (%d/%d explored, %.1f s)\n", layout.c_str(), r["decisions"].get<int>(),
                r["decision_ms_median"].get<double>(), r["decision_ms_p95"].get<double>(), r["successes"].get<int>(), o.episodes,
                r["seconds"].get<double>());
  }
  if (result.contains("median_6x6_over_3x3")) std::printf("  6x6 median / 3x3 median: %.3f\n", result["median_6x6_over_3x3"].get<double>());
  std::printf("  peak RSS: %.1f MB\n", result["peak_rss_mb"].get<double>());
}

void setup(CLI::App& app) {
  auto o = std::make_shared<BenchOptions>();
  app.add_option("--episodes", o->episodes, "exploration episodes per layout")->capture_default_str()->check(CLI::Range(1, 1000));
  app.add_option("--first-seed", o->first_seed, "first maze seed (validation seeds are below 100000)")->capture_default_str();
  app.add_option("--rooms", o->rooms, "comma-separated layouts")->delimiter(',')->capture_default_str();
  app.add_flag("--json", o->json, "print one JSON object");
  add_haif_agent_flags(app, o->haif);
  app.callback([o] { run(*o); });
}

HAIF_REGISTER_COMMAND({{"bench", "agent"}, "Decision time (median, p95) and peak memory of the haif agent on one thread", setup});

}  // namespace cmd_bench_agent
}  // namespace haif::tools
