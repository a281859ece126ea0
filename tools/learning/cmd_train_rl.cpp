// `haif train rl --method count|rnd|icm|cbet|noveld|e3b`: train one of the paper's learned RL baselines
// (training/rl, docs/RL_BASELINES.md). The run folder, resume, threads and the closing summary
// are those of `haif train ego|allo`.
#include <memory>
#include <optional>
#include <string>

#include "../command_registry.hpp"
#include "haif/core/stop.hpp"
#include "haif/rl/train_rl.hpp"
#include "train_options.hpp"

namespace haif::tools {
namespace cmd_train_rl {

struct Flags {
  TrainFlags train;
  std::string method;
  std::int64_t updates = 0;
  std::optional<std::uint64_t> seed;
};

void run(const Flags& flags) {
  const RunFolder folder = resolve_run_folder(flags.train);
  rl::RlRequest request;
  if (!flags.method.empty()) request.method = rl::parse_method(flags.method);
  request.config_path = flags.train.config_path;
  request.updates = flags.updates;
  request.seed = flags.seed;
  request.minutes = flags.train.minutes;
  request.run.run_dir = folder.dir;
  request.run.resume = folder.resume;
  request.run.threads = folder.threads;
  request.run.progress = folder.progress;
  install_stop_handlers();
  const training::RunResult result = rl::train_rl(request);
  print_run_summary(folder, result.step, result.seconds, result.last_validation);
  if (result.last_validation.contains("goal_success")) std::printf("validation: %s\n", result.last_validation.dump().c_str());
  std::printf("curves:     %s/curves.csv, %s/metrics.jsonl; export with `haif export rl --run %s --out weights/rl/<method>.pt`\n",
              folder.dir.c_str(), folder.dir.c_str(), folder.dir.c_str());
}

void setup(CLI::App& app) {
  auto flags = std::make_shared<Flags>();
  app.add_option("--method", flags->method, "intrinsic reward: count, rnd, icm, cbet, noveld or e3b (required for a new run)");
  app.add_option("--out", flags->train.out, "run folder to create (checkpoint.pt, final.pt, metrics.jsonl, curves.csv)");
  app.add_option("--resume", flags->train.resume, "run folder to continue from its checkpoint.pt");
  app.add_option("--config", flags->train.config_path, "JSON config: optional \"net\", \"learner\", \"intrinsic\", \"mazes\", \"validation\" sections (docs/RL_BASELINES.md)");
  app.add_option("--updates", flags->updates, "override learner.updates (each: envs x unroll frames)")->check(CLI::Range(1, 100000000));
  app.add_option("--seed", flags->seed, "override learner.seed (a new run only)");
  app.add_option("--minutes", flags->train.minutes, "override learner.minutes (wall-clock budget, 0 = none)")->check(CLI::Range(0.0, 1e6));
  app.add_option("--threads", flags->train.threads, "LibTorch threads (default: all cores)")->check(CLI::Range(1, 256));
  app.add_flag("--quiet", flags->train.quiet, "no progress bar");
  app.callback([flags] { run(*flags); });
}

HAIF_REGISTER_COMMAND({{"train", "rl"}, "Train an RL baseline (Count, RND, ICM, C-BET, NovelD or E3B) on the training mazes", setup});

}  // namespace cmd_train_rl
}  // namespace haif::tools
