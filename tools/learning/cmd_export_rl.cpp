// `haif export rl`: ship a finished RL run as weights/rl/<method>.pt and its model card, bound
// (sha256 and update count) to the validation the run wrote for exactly those bytes, as
// `haif export ego|allo` binds the world models' cards to their evaluations (model_card.hpp).
#include <filesystem>
#include <memory>
#include <string>

#include "../command_registry.hpp"
#include "haif/core/config.hpp"
#include "haif/core/error.hpp"
#include "haif/core/files.hpp"
#include "haif/rl/rl_policy.hpp"
#include "model_card.hpp"

namespace haif::tools {
namespace cmd_export_rl {

struct Options {
  std::string run;
  std::string eval_json;  // default RUN/validation.json
  std::string out;
  std::string command;
};

void run(const Options& o) {
  const std::string final_path = o.run + "/final.pt";
  const rl::RlCheckpointInfo checkpoint = rl::check_rl_checkpoint(final_path);
  const std::string eval_path = o.eval_json.empty() ? o.run + "/validation.json" : o.eval_json;
  const nlohmann::json metrics = load_json_file(eval_path);
  if (!metrics.contains("goal_success")) throw FormatError(eval_path + ": not the validation.json of `haif train rl`");
  nlohmann::json run = checkpoint.run;
  // The card's "model" and "train" sections: the network and the learner with its intrinsic reward.
  const nlohmann::json config = checkpoint.config.to_json();
  run["model"] = {{"architecture", "conv3x3x3 (ELU) -> FC -> FC (ReLU) -> LSTMCell -> policy, baseline"}, {"net", config["net"]}};
  run["train"] = {{"method", config["method"]}, {"learner", config["learner"]}, {"intrinsic", config["intrinsic"]}};
  run["data"] = {{"mazes", config["mazes"]}, {"frames", run.value("frames", 0LL)}};
  // What a reader comparing with the papers must know first; docs/RL_BASELINES.md has the rest.
  run["train"]["departures"] =
      "network FC/LSTM " + std::to_string(checkpoint.config.net.hidden) + " with one LSTM layer (the C-BET code: 1024, two layers, 17.9 M parameters); " +
      std::to_string(run.value("frames", 0LL)) + " frames (the C-BET code: 50 M); a synchronous V-trace learner over " +
      std::to_string(checkpoint.config.learner.envs) + " environments (the C-BET code: 40 asynchronous actors); docs/RL_BASELINES.md";
  const std::string method = rl::method_name(checkpoint.config.method);
  // weights/rl/ is not in a fresh clone: the first export makes it.
  const std::string parent = std::filesystem::path(o.out).parent_path().string();
  if (!parent.empty()) ensure_directory(parent);
  const std::string command = o.command.empty() ? "tools/train_rl_weights.sh " + method : o.command;
  ship_weights({final_path, "rl:" + method, static_cast<long long>(checkpoint.step), run}, metrics,
               {"goal_success", "coverage", "explored_90"}, o.out, command,
               "haif export rl --run " + portable_path(o.run) + (o.eval_json.empty() ? "" : " --eval " + portable_path(o.eval_json)) +
                   " --out " + portable_path(o.out));
}

void setup(CLI::App& app) {
  auto o = std::make_shared<Options>();
  app.add_option("--run", o->run, "finished `haif train rl` run folder (holds final.pt and validation.json)")->required();
  app.add_option("--eval", o->eval_json, "validation bound to final.pt (default RUN/validation.json)");
  app.add_option("--out", o->out, "weights file to write, e.g. weights/rl/count.pt; the card goes beside it as .json")->required();
  app.add_option("--command", o->command, "the command that reproduces these weights, recorded in the card (default: tools/train_rl_weights.sh METHOD)");
  app.callback([o] { run(*o); });
}

HAIF_REGISTER_COMMAND({{"export", "rl"}, "Copy an RL run's final policy to weights/rl/ and write its model card", setup});

}  // namespace cmd_export_rl
}  // namespace haif::tools
