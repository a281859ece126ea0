#include "haif/rl/rl_config.hpp"

#include "haif/core/config.hpp"
#include "haif/core/error.hpp"

namespace haif::rl {

const char* method_name(Method method) {
  switch (method) {
    case Method::Count: return "count";
    case Method::Rnd: return "rnd";
    case Method::Icm: return "icm";
    case Method::Cbet: return "cbet";
  }
  return "?";
}

Method parse_method(const std::string& name) {
  for (Method m : {Method::Count, Method::Rnd, Method::Icm, Method::Cbet}) {
    if (name == method_name(m)) return m;
  }
  throw UsageError("method: expected count, rnd, icm or cbet, got '" + name + "'");
}

double RlConfig::intrinsic_coefficient() const {
  if (intrinsic.coefficient >= 0.0) return intrinsic.coefficient;
  return method == Method::Count || method == Method::Cbet ? 0.005 : 0.1;
}

void RlConfig::validate() const {
  require_config(net.conv_channels >= 1 && net.conv_channels <= 256, "net.conv_channels", "must be in 1..256");
  require_config(net.hidden >= 1 && net.hidden <= 4096, "net.hidden", "must be in 1..4096");
  require_config(net.embedding >= 1 && net.embedding <= 1024, "net.embedding", "must be in 1..1024");
  const LearnerConfig& l = learner;
  require_config(l.envs >= 1 && l.envs <= 1024, "learner.envs", "must be in 1..1024");
  require_config(l.unroll >= 1 && l.unroll <= 1000, "learner.unroll", "must be in 1..1000");
  require_config(l.updates >= 1, "learner.updates", "must be >= 1");
  require_config(l.minutes >= 0.0, "learner.minutes", "must be >= 0");
  require_config(l.learning_rate > 0.0 && l.learning_rate < 1.0, "learner.learning_rate", "must be in (0, 1)");
  require_config(l.rmsprop_alpha > 0.0 && l.rmsprop_alpha < 1.0, "learner.rmsprop_alpha", "must be in (0, 1)");
  require_config(l.rmsprop_eps > 0.0, "learner.rmsprop_eps", "must be > 0");
  require_config(l.lr_decay_frames > 0.0, "learner.lr_decay_frames", "must be > 0");
  require_config(l.discount >= 0.0 && l.discount <= 1.0, "learner.discount", "must be in [0, 1]");
  require_config(l.entropy_cost >= 0.0 && l.baseline_cost >= 0.0, "learner.*_cost", "must be >= 0");
  require_config(l.grad_clip > 0.0 && l.reward_clip > 0.0, "learner.grad_clip/reward_clip", "must be > 0");
  require_config(l.env_threads >= 1 && l.env_threads <= 32, "learner.env_threads", "must be in 1..32");
  require_config(l.log_every >= 1 && l.validate_every >= 1 && l.checkpoint_every >= 1, "learner.*_every", "must be >= 1");
  const IntrinsicConfig& i = intrinsic;
  require_config(i.count_reset_probability >= 0.0 && i.count_reset_probability <= 1.0, "intrinsic.count_reset_probability", "must be in [0, 1]");
  require_config(i.embedding_learning_rate > 0.0 && i.embedding_learning_rate < 1.0, "intrinsic.embedding_learning_rate", "must be in (0, 1)");
  require_config(i.rnd_loss_cost >= 0.0 && i.forward_loss_cost >= 0.0 && i.inverse_loss_cost >= 0.0, "intrinsic.*_loss_cost", "must be >= 0");
  require_config(i.transfer_from.empty() || method == Method::Cbet, "intrinsic.transfer_from", "only C-BET transfers a pre-trained explorer");
  require_config(i.extrinsic || i.transfer_from.empty(), "intrinsic.extrinsic", "a transfer run learns from the extrinsic reward");
  require_config(!mazes.room_sizes.empty(), "mazes.room_sizes", "must name at least one room size");
  for (int size : mazes.room_sizes) require_config(size >= 3 && size <= 12, "mazes.room_sizes", "each must be in 3..12");
  require_config(l.envs % static_cast<int>(mazes.room_sizes.size()) == 0, "learner.envs", "must be a multiple of the number of mazes.room_sizes");
  require_config(mazes.rows >= 1 && mazes.rows <= 10 && mazes.cols >= 1 && mazes.cols <= 10, "mazes.rows/cols", "must be in 1..10");
  require_config(mazes.mazes_per_size >= 1, "mazes.mazes_per_size", "must be >= 1");
  require_config(l.envs / static_cast<int>(mazes.room_sizes.size()) <= mazes.mazes_per_size, "mazes.mazes_per_size",
                 "must be at least the environments per room size (learner.envs / room sizes), so that each starts on a training maze");
  require_config(mazes.first_seed + static_cast<std::uint64_t>(mazes.mazes_per_size) <= 100000, "mazes.first_seed",
                 "training seeds must stay below 100000 (seeds >= 100000 are held out)");
  require_config(mazes.max_steps >= 0 && validation.max_steps >= 0, "max_steps", "must be >= 0");
  const ValidationConfig& v = validation;
  require_config(v.rows >= 1 && v.rows <= 10 && v.cols >= 1 && v.cols <= 10, "validation.rows/cols", "must be in 1..10");
  require_config(v.room_size >= 3 && v.room_size <= 12, "validation.room_size", "must be in 3..12");
  require_config(v.episodes >= 1 && v.episodes <= 1024, "validation.episodes", "must be in 1..1024");
  require_config(v.first_seed + static_cast<std::uint64_t>(v.episodes) <= 100000, "validation.first_seed",
                 "validation seeds must stay below 100000 (seeds >= 100000 are held out)");
}

namespace {

void read_net(ConfigReader r, NetConfig& c) {
  r.read("conv_channels", c.conv_channels);
  r.read("hidden", c.hidden);
  r.read("embedding", c.embedding);
  r.finish();
}

void read_learner(ConfigReader r, LearnerConfig& c) {
  r.read("envs", c.envs);
  r.read("unroll", c.unroll);
  r.read("updates", c.updates);
  r.read("minutes", c.minutes);
  r.read("learning_rate", c.learning_rate);
  r.read("rmsprop_alpha", c.rmsprop_alpha);
  r.read("rmsprop_eps", c.rmsprop_eps);
  r.read("lr_decay_frames", c.lr_decay_frames);
  r.read("discount", c.discount);
  r.read("entropy_cost", c.entropy_cost);
  r.read("baseline_cost", c.baseline_cost);
  r.read("grad_clip", c.grad_clip);
  r.read("reward_clip", c.reward_clip);
  r.read("env_threads", c.env_threads);
  r.read("seed", c.seed);
  r.read("log_every", c.log_every);
  r.read("validate_every", c.validate_every);
  r.read("checkpoint_every", c.checkpoint_every);
  r.finish();
}

void read_intrinsic(ConfigReader r, IntrinsicConfig& c) {
  r.read("coefficient", c.coefficient);
  r.read("extrinsic", c.extrinsic);
  r.read("count_reset_probability", c.count_reset_probability);
  r.read("embedding_learning_rate", c.embedding_learning_rate);
  r.read("rnd_loss_cost", c.rnd_loss_cost);
  r.read("forward_loss_cost", c.forward_loss_cost);
  r.read("inverse_loss_cost", c.inverse_loss_cost);
  r.read("transfer_from", c.transfer_from);
  r.finish();
}

void read_mazes(ConfigReader r, MazeSetConfig& c) {
  r.read("rows", c.rows);
  r.read("cols", c.cols);
  r.read("room_sizes", c.room_sizes);
  r.read("first_seed", c.first_seed);
  r.read("mazes_per_size", c.mazes_per_size);
  r.read("max_steps", c.max_steps);
  r.finish();
}

void read_validation(ConfigReader r, ValidationConfig& c) {
  r.read("rows", c.rows);
  r.read("cols", c.cols);
  r.read("room_size", c.room_size);
  r.read("first_seed", c.first_seed);
  r.read("episodes", c.episodes);
  r.read("max_steps", c.max_steps);
  r.read("greedy", c.greedy);
  r.finish();
}

}  // namespace

RlConfig RlConfig::from_json(const nlohmann::json& object, const std::string& where) {
  RlConfig c;
  ConfigReader r(object, where);
  std::string method = method_name(c.method);
  r.read("method", method);
  c.method = parse_method(method);
  if (r.has("net")) read_net(r.child("net"), c.net);
  if (r.has("learner")) read_learner(r.child("learner"), c.learner);
  if (r.has("intrinsic")) read_intrinsic(r.child("intrinsic"), c.intrinsic);
  if (r.has("mazes")) read_mazes(r.child("mazes"), c.mazes);
  if (r.has("validation")) read_validation(r.child("validation"), c.validation);
  r.finish();
  c.validate();
  return c;
}

nlohmann::json RlConfig::to_json() const {
  const LearnerConfig& l = learner;
  const IntrinsicConfig& i = intrinsic;
  return {
      {"method", method_name(method)},
      {"net", {{"conv_channels", net.conv_channels}, {"hidden", net.hidden}, {"embedding", net.embedding}}},
      {"learner",
       {{"envs", l.envs}, {"unroll", l.unroll}, {"updates", l.updates}, {"minutes", l.minutes}, {"learning_rate", l.learning_rate},
        {"rmsprop_alpha", l.rmsprop_alpha}, {"rmsprop_eps", l.rmsprop_eps}, {"lr_decay_frames", l.lr_decay_frames},
        {"discount", l.discount}, {"entropy_cost", l.entropy_cost}, {"baseline_cost", l.baseline_cost}, {"grad_clip", l.grad_clip},
        {"reward_clip", l.reward_clip}, {"env_threads", l.env_threads}, {"seed", l.seed}, {"log_every", l.log_every},
        {"validate_every", l.validate_every}, {"checkpoint_every", l.checkpoint_every}}},
      {"intrinsic",
       {{"coefficient", intrinsic_coefficient()}, {"extrinsic", i.extrinsic}, {"count_reset_probability", i.count_reset_probability},
        {"embedding_learning_rate", i.embedding_learning_rate}, {"rnd_loss_cost", i.rnd_loss_cost},
        {"forward_loss_cost", i.forward_loss_cost}, {"inverse_loss_cost", i.inverse_loss_cost}, {"transfer_from", i.transfer_from}}},
      {"mazes",
       {{"rows", mazes.rows}, {"cols", mazes.cols}, {"room_sizes", mazes.room_sizes}, {"first_seed", mazes.first_seed},
        {"mazes_per_size", mazes.mazes_per_size}, {"max_steps", mazes.max_steps}}},
      {"validation",
       {{"rows", validation.rows}, {"cols", validation.cols}, {"room_size", validation.room_size}, {"first_seed", validation.first_seed},
        {"episodes", validation.episodes}, {"max_steps", validation.max_steps}, {"greedy", validation.greedy}}},
  };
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
