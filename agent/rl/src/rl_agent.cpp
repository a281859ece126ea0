#include "haif/rl_agent/rl_agent.hpp"

#include <filesystem>
#include <memory>

#include "haif/core/config.hpp"
#include "haif/core/error.hpp"
#include "haif/core/hash.hpp"
#include "haif/rl/rl_policy.hpp"

namespace haif::rl_agent {
namespace {

struct Options {
  std::string weights;
  std::string sha256;  // when set, the weights file must hash to it (haif eval --rl-weights sets it)
  bool greedy = true;
};

Options read_options(const std::string& method, const nlohmann::json& json) {
  Options o;
  o.weights = default_weights(method);
  ConfigReader reader(json, "agent options");
  reader.read("weights", o.weights);
  reader.read("sha256", o.sha256);
  reader.read("greedy", o.greedy);
  reader.finish();
  if (!std::filesystem::is_regular_file(o.weights)) {
    throw FormatError(o.weights + ": no such RL policy file (train one with `haif train rl --method " + method + "` and `haif export rl`)");
  }
  if (!o.sha256.empty() && sha256_file_hex(o.weights) != o.sha256) {
    throw FormatError(o.weights + ": its sha256 is not " + o.sha256.substr(0, 12) + "...: the file changed since these episodes were keyed");
  }
  return o;
}

class RlAgent : public agent::Agent {
 public:
  RlAgent(std::string method, const Options& options) : method_(std::move(method)), policy_(options.weights), greedy_(options.greedy) {
    if (rl::method_name(policy_.config().method) != method_) {
      throw FormatError(options.weights + ": a policy trained with " + rl::method_name(policy_.config().method) + ", not " + method_);
    }
  }
  std::string name() const override { return "rl:" + method_; }
  void begin_episode(const agent::TaskInfo& task, const env::Observation&) override {
    policy_.reset();
    policy_.reset_sampler(task.seed);
  }
  void change_task(const agent::TaskInfo&, const env::Observation&) override {}
  agent::StepOutput act(const env::Observation& observation) override {
    agent::StepOutput out;
    out.action = static_cast<env::Action>(policy_.act(observation.symbolic.data(), greedy_));
    return out;
  }

 private:
  std::string method_;
  rl::RlPolicy policy_;
  bool greedy_;
};

}  // namespace

std::string default_weights(const std::string& method) { return std::string(HAIF_WEIGHTS_DIR) + "/rl/" + method + ".pt"; }

void add_rl_agents(agent::AgentFactory& factory) {
  const char* descriptions[][2] = {
      {"count", "RL baseline: recurrent actor-critic with a visit-count bonus (weights/rl/count.pt)"},
      {"rnd", "RL baseline: recurrent actor-critic with random network distillation (weights/rl/rnd.pt)"},
      {"icm", "RL baseline: recurrent actor-critic with ICM curiosity (weights/rl/icm.pt)"},
      {"cbet", "RL baseline: C-BET explorer and transfer policy (weights/rl/cbet.pt)"},
      {"noveld", "RL baseline: recurrent actor-critic with NovelD and an episodic count (weights/rl/noveld.pt)"},
      {"e3b", "RL baseline: recurrent actor-critic with E3B's elliptical episodic bonus (weights/rl/e3b.pt)"},
  };
  for (const auto& [method_text, description] : descriptions) {
    const std::string method = method_text;
    factory.add(
        "rl:" + method, description, false,
        [method](const agent::AgentContext& c) { return std::make_unique<RlAgent>(method, read_options(method, c.options)); },
        [method](const nlohmann::json& options) { RlAgent probe(method, read_options(method, options)); });
  }
}

}  // namespace haif::rl_agent
