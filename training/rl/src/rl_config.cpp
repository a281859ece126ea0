#include "haif/rl/rl_config.hpp"

#include <type_traits>

#include "haif/core/config.hpp"
#include "haif/core/error.hpp"
#include "haif/core/knobs.hpp"

namespace haif::rl {

const char* method_name(Method method) {
  switch (method) {
    case Method::Count: return "count";
    case Method::Rnd: return "rnd";
    case Method::Icm: return "icm";
    case Method::Cbet: return "cbet";
    case Method::Noveld: return "noveld";
    case Method::E3b: return "e3b";
  }
  return "?";
}

Method parse_method(const std::string& name) {
  for (Method m : {Method::Count, Method::Rnd, Method::Icm, Method::Cbet, Method::Noveld, Method::E3b}) {
    if (name == method_name(m)) return m;
  }
  throw UsageError("method: expected count, rnd, icm, cbet, noveld or e3b, got '" + name + "'");
}

double RlConfig::intrinsic_coefficient() const {
  if (intrinsic.coefficient >= 0.0) return intrinsic.coefficient;
  if (method == Method::Count || method == Method::Cbet) return 0.005;
  // The NovelD code's MiniGrid runs (intrinsic_reward_coef 0.05). E3B: the shipped recipe's, chosen
  // on validation (docs/RL_BASELINES.md); the E3B code's 1.0 taught the policy to shun the goal,
  // which ends the episode and its bonus.
  if (method == Method::Noveld) return 0.05;
  return method == Method::E3b ? 0.01 : 0.1;
}

namespace {

// The field table: every knob once, with its key and rule, in the order of the file's sections.
template <class Config, class Visit>
void for_each_rl_knob(Config& c, Visit&& visit) {
  visit("method", c.method, knobs::anything());
  visit("net.conv_channels", c.net.conv_channels, knobs::closed(1, 256, "must be in 1..256"));
  visit("net.hidden", c.net.hidden, knobs::closed(1, 4096, "must be in 1..4096"));
  visit("net.embedding", c.net.embedding, knobs::closed(1, 1024, "must be in 1..1024"));
  visit("learner.envs", c.learner.envs, knobs::closed(1, 1024, "must be in 1..1024"));
  visit("learner.unroll", c.learner.unroll, knobs::closed(1, 1000, "must be in 1..1000"));
  visit("learner.updates", c.learner.updates, knobs::at_least(1, "must be >= 1"));
  visit("learner.minutes", c.learner.minutes, knobs::at_least(0, "must be >= 0"));
  visit("learner.learning_rate", c.learner.learning_rate, knobs::open(0, 1, "must be in (0, 1)"));
  visit("learner.rmsprop_alpha", c.learner.rmsprop_alpha, knobs::open(0, 1, "must be in (0, 1)"));
  visit("learner.rmsprop_eps", c.learner.rmsprop_eps, knobs::above(0, "must be > 0"));
  visit("learner.lr_decay_frames", c.learner.lr_decay_frames, knobs::above(0, "must be > 0"));
  visit("learner.discount", c.learner.discount, knobs::closed(0, 1, "must be in [0, 1]"));
  visit("learner.entropy_cost", c.learner.entropy_cost, knobs::at_least(0, "must be >= 0"));
  visit("learner.baseline_cost", c.learner.baseline_cost, knobs::at_least(0, "must be >= 0"));
  visit("learner.grad_clip", c.learner.grad_clip, knobs::above(0, "must be > 0"));
  visit("learner.reward_clip", c.learner.reward_clip, knobs::above(0, "must be > 0"));
  visit("learner.env_threads", c.learner.env_threads, knobs::closed(1, 32, "must be in 1..32"));
  visit("learner.seed", c.learner.seed, knobs::anything());
  visit("learner.log_every", c.learner.log_every, knobs::at_least(1, "must be >= 1"));
  visit("learner.validate_every", c.learner.validate_every, knobs::at_least(1, "must be >= 1"));
  visit("learner.checkpoint_every", c.learner.checkpoint_every, knobs::at_least(1, "must be >= 1"));
  visit("intrinsic.coefficient", c.intrinsic.coefficient, knobs::anything());
  visit("intrinsic.extrinsic", c.intrinsic.extrinsic, knobs::anything());
  visit("intrinsic.count_reset_probability", c.intrinsic.count_reset_probability, knobs::closed(0, 1, "must be in [0, 1]"));
  visit("intrinsic.embedding_learning_rate", c.intrinsic.embedding_learning_rate, knobs::open(0, 1, "must be in (0, 1)"));
  visit("intrinsic.rnd_loss_cost", c.intrinsic.rnd_loss_cost, knobs::at_least(0, "must be >= 0"));
  visit("intrinsic.forward_loss_cost", c.intrinsic.forward_loss_cost, knobs::at_least(0, "must be >= 0"));
  visit("intrinsic.inverse_loss_cost", c.intrinsic.inverse_loss_cost, knobs::at_least(0, "must be >= 0"));
  visit("intrinsic.noveld_scale", c.intrinsic.noveld_scale, knobs::closed(0, 1, "must be in [0, 1]"));
  visit("intrinsic.ridge", c.intrinsic.ridge, knobs::above(0, "must be > 0"));
  visit("intrinsic.normalise", c.intrinsic.normalise, knobs::anything());
  visit("intrinsic.transfer_from", c.intrinsic.transfer_from, knobs::anything());
  visit("mazes.rows", c.mazes.rows, knobs::closed(1, 10, "must be in 1..10"));
  visit("mazes.cols", c.mazes.cols, knobs::closed(1, 10, "must be in 1..10"));
  visit("mazes.room_sizes", c.mazes.room_sizes, knobs::closed(3, 12, "each must be in 3..12"));
  visit("mazes.first_seed", c.mazes.first_seed, knobs::anything());
  visit("mazes.mazes_per_size", c.mazes.mazes_per_size, knobs::at_least(1, "must be >= 1"));
  visit("mazes.max_steps", c.mazes.max_steps, knobs::at_least(0, "must be >= 0"));
  visit("validation.rows", c.validation.rows, knobs::closed(1, 10, "must be in 1..10"));
  visit("validation.cols", c.validation.cols, knobs::closed(1, 10, "must be in 1..10"));
  visit("validation.room_size", c.validation.room_size, knobs::closed(3, 12, "must be in 3..12"));
  visit("validation.first_seed", c.validation.first_seed, knobs::anything());
  visit("validation.episodes", c.validation.episodes, knobs::closed(1, 1024, "must be in 1..1024"));
  visit("validation.max_steps", c.validation.max_steps, knobs::at_least(0, "must be >= 0"));
  visit("validation.greedy", c.validation.greedy, knobs::anything());
}

// The method is the one knob that is no plain value: it travels as its name, and an enum holds
// no bad value to check.
template <class Value>
constexpr bool is_method = std::is_same_v<std::decay_t<Value>, Method>;

}  // namespace

void RlConfig::validate() const {
  for_each_rl_knob(*this, [](const char* key, const auto& value, const knobs::Rule& rule) {
    if constexpr (!is_method<decltype(value)>) knobs::check(key, value, rule);
  });
  const LearnerConfig& l = learner;
  const IntrinsicConfig& i = intrinsic;
  require_config(i.transfer_from.empty() || method == Method::Cbet, "intrinsic.transfer_from", "only C-BET transfers a pre-trained explorer");
  require_config(i.extrinsic || i.transfer_from.empty(), "intrinsic.extrinsic", "a transfer run learns from the extrinsic reward");
  require_config(!i.normalise || method == Method::Noveld || method == Method::E3b, "intrinsic.normalise", "only NovelD and E3B normalise their bonus");
  require_config(!mazes.room_sizes.empty(), "mazes.room_sizes", "must name at least one room size");
  require_config(l.envs % static_cast<int>(mazes.room_sizes.size()) == 0, "learner.envs", "must be a multiple of the number of mazes.room_sizes");
  require_config(l.envs / static_cast<int>(mazes.room_sizes.size()) <= mazes.mazes_per_size, "mazes.mazes_per_size",
                 "must be at least the environments per room size (learner.envs / room sizes), so that each starts on a training maze");
  require_config(mazes.first_seed + static_cast<std::uint64_t>(mazes.mazes_per_size) <= 100000, "mazes.first_seed",
                 "training seeds must stay below 100000 (seeds >= 100000 are held out)");
  const ValidationConfig& v = validation;
  require_config(v.first_seed + static_cast<std::uint64_t>(v.episodes) <= 100000, "validation.first_seed",
                 "validation seeds must stay below 100000 (seeds >= 100000 are held out)");
}

RlConfig RlConfig::from_json(const nlohmann::json& object, const std::string& where) {
  RlConfig c;
  ConfigReader top(object, where);
  knobs::Reader reader(top);
  for_each_rl_knob(c, [&reader](const char* key, auto& value, const knobs::Rule& rule) {
    if constexpr (is_method<decltype(value)>) {
      std::string name = method_name(value);
      reader.read(key, name);
      value = parse_method(name);
    } else {
      reader(key, value, rule);
    }
  });
  reader.finish();
  c.validate();
  return c;
}

nlohmann::json RlConfig::to_json() const {
  // A saved config names the coefficient the run trained with, not "the method's default".
  RlConfig resolved = *this;
  resolved.intrinsic.coefficient = intrinsic_coefficient();
  nlohmann::json out = nlohmann::json::object();
  const knobs::Writer write{out};
  for_each_rl_knob(resolved, [&write, &out](const char* key, const auto& value, const knobs::Rule& rule) {
    if constexpr (is_method<decltype(value)>) {
      out[key] = method_name(value);
    } else {
      write(key, value, rule);
    }
  });
  return out;
}

RlConfig load_rl_config(const std::string& path, Method method) {
  if (path.empty()) {
    RlConfig c;
    c.method = method;
    c.validate();
    return c;
  }
  nlohmann::json file = load_json_file(path);
  if (!file.is_object()) throw ConfigError(path + ": expected a JSON object");
  if (file.contains("method") && file["method"].is_string() && file["method"].get<std::string>() != method_name(method)) {
    throw ConfigError(path + ": method is '" + file["method"].get<std::string>() + "', but --method says '" + method_name(method) + "'");
  }
  file["method"] = method_name(method);
  return RlConfig::from_json(file, path);
}

}  // namespace haif::rl
