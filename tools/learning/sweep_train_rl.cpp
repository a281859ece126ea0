// A training sweep's runs (docs/SWEEPS.md, "Training sweeps") through the RL trainer of `haif
// train rl`. A point is one method and one seed. It trains with its config's learner.minutes set
// to 0 and one thread, so that its weights follow from the config, the seed and the update count
// alone, never from how loaded the node was. C-BET's point is its two stages, pre-training then
// transfer, in one run folder: the transfer reads the explorer its own first stage trained.
#include <filesystem>
#include <string>
#include <vector>

#include "../sweep_training.hpp"
#include "haif/core/config.hpp"
#include "haif/core/error.hpp"
#include "haif/rl/rl_config.hpp"
#include "haif/rl/train_rl.hpp"

namespace haif::tools {
namespace sweep_train_rl {

constexpr const char* kExploreStage = "cbet-explore";

// The stages a method trains, in order; each names its config in the spec's "configs".
std::vector<std::string> stages_of(rl::Method method) {
  if (method == rl::Method::Cbet) return {kExploreStage, "cbet"};
  return {rl::method_name(method)};
}

// The spec's config for a stage, else the shipped recipe's (tools/train_rl_weights.sh).
std::string config_path(const sweep::TrainSpec& train, const std::string& stage) {
  const auto given = train.configs.find(stage);
  if (given != train.configs.end()) return given->second;
  return "training/configs/rl_" + std::string(stage == kExploreStage ? "cbet_explore" : stage) + ".json";
}

rl::RlConfig stage_config(const std::string& path, rl::Method method, std::uint64_t seed, std::int64_t updates) {
  rl::RlConfig config = rl::load_rl_config(path, method);
  config.learner.seed = seed;
  if (updates > 0) config.learner.updates = updates;
  config.learner.minutes = 0.0;
  config.validate();
  return config;
}

rl::Method spec_method(const std::string& name) {
  try {
    return rl::parse_method(name);
  } catch (const Error& e) {
    throw ConfigError(std::string("train.methods: ") + e.what());
  }
}

sweep::ResolvedAgent resolve_point(const sweep::TrainSpec& train, const std::string& method_name, std::uint64_t seed) {
  for (const auto& [stage, path] : train.configs) {
    (void)path;
    bool known = false;
    for (const auto& other : train.methods) {
      for (const auto& s : stages_of(spec_method(other))) known = known || s == stage;
    }
    if (!known) throw ConfigError("train.configs." + stage + ": no method of the spec trains a stage of this name");
  }
  const rl::Method method = spec_method(method_name);
  sweep::ResolvedAgent out;
  out.options = {{"updates", train.updates}, {"stages", nlohmann::json::array()}};
  out.identity = nlohmann::json::object();
  for (const auto& stage : stages_of(method)) {
    const std::string path = config_path(train, stage);
    if (!std::filesystem::is_regular_file(path)) throw ConfigError("train.configs." + stage + ": no such file: " + path);
    rl::RlConfig config = stage_config(path, method, seed, train.updates);
    if (stage == kExploreStage) {
      require_config(!config.intrinsic.extrinsic && config.intrinsic.transfer_from.empty(), path,
                     "C-BET's first stage is intrinsic-only pre-training (intrinsic.extrinsic false, no transfer_from)");
    } else if (method == rl::Method::Cbet) {
      require_config(!config.intrinsic.transfer_from.empty(), path, "C-BET's second stage is a transfer (intrinsic.transfer_from)");
      // The explorer is the run's own first stage, which the identity already holds.
      config.intrinsic.transfer_from.clear();
    }
    out.options["stages"].push_back({{"name", stage}, {"config", std::filesystem::absolute(path).lexically_normal().string()}});
    out.identity[stage] = config.to_json();
  }
  return out;
}

// Trains one stage in `dir` (resuming an interrupted attempt); done once its validation.json is
// written, which `haif train rl` does only after its last update.
void train_stage(const nlohmann::json& stage, rl::Method method, std::uint64_t seed, std::int64_t updates, const std::string& dir,
                 const std::string& transfer_from, bool progress) {
  if (std::filesystem::exists(dir + "/validation.json")) return;
  rl::RlRequest request;
  request.method = method;
  request.updates = updates;
  request.minutes = 0.0;
  request.run.run_dir = dir;
  request.run.threads = 1;
  request.run.progress = progress;
  request.run.resume = std::filesystem::exists(dir + "/checkpoint.pt");
  if (!request.run.resume) {
    request.config_path = stage.at("config").get<std::string>();
    request.seed = seed;
    request.transfer_from = transfer_from;
  }
  std::filesystem::create_directories(dir);
  rl::train_rl(request);
}

nlohmann::json run_point(const nlohmann::json& execution, const std::string& folder, bool progress) {
  const rl::Method method = rl::parse_method(execution.at("method").get<std::string>());
  const auto seed = execution.at("seed").get<std::uint64_t>();
  const nlohmann::json& options = execution.at("options");
  const auto updates = options.at("updates").get<std::int64_t>();
  std::string previous;
  for (const auto& stage : options.at("stages")) {
    const std::string dir = folder + "/" + stage.at("name").get<std::string>();
    train_stage(stage, method, seed, updates, dir, previous.empty() ? "" : previous + "/final.pt", progress);
    previous = dir;
  }
  const nlohmann::json validation = load_json_file(previous + "/validation.json");
  nlohmann::json metrics = {{"updates", validation.at("checkpoint_step")}, {"frames", validation.at("frames")},
                            {"checkpoint", validation.at("checkpoint")}, {"checkpoint_sha256", validation.at("checkpoint_sha256")}};
  for (const char* key : {"episodes", "goal_success", "return", "steps", "coverage", "explored_90"}) metrics[key] = validation.at(key);
  // The learning curves the sweep's report draws, relative to the run folder so it can move.
  const std::string last_stage = options.at("stages").back().at("name").get<std::string>();
  metrics["metrics_file"] = last_stage + "/metrics.jsonl";
  // Over all stages: the rate a researcher plans a budget with.
  double frames = 0.0, seconds = 0.0;
  for (const auto& stage : options.at("stages")) {
    const nlohmann::json stage_validation = load_json_file(folder + "/" + stage.at("name").get<std::string>() + "/validation.json");
    frames += stage_validation.at("frames").get<double>();
    seconds += stage_validation.value("trained_seconds", 0.0);
  }
  metrics["frames_per_s"] = seconds > 0.0 ? frames / seconds : 0.0;
  return metrics;
}

const bool registered = [] {
  sweep_trainer().resolve = resolve_point;
  sweep_trainer().run = run_point;
  return true;
}();

}  // namespace sweep_train_rl
}  // namespace haif::tools
