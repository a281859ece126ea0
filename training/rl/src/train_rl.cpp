#include "haif/rl/train_rl.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>

#include <spdlog/spdlog.h>
#include <torch/torch.h>

#include "curves.hpp"
#include "haif/core/error.hpp"
#include "haif/core/files.hpp"
#include "haif/core/hash.hpp"
#include "haif/core/rng.hpp"
#include "rl_checkpoint.hpp"
#include "rollout.hpp"
#include "train_loop.hpp"
#include "validation.hpp"
#include "vtrace.hpp"

namespace haif::rl {
namespace {

using Clock = std::chrono::steady_clock;

// The run's config and networks: read back from the checkpoint, or fresh from the config file.
struct Start {
  RlConfig config;
  RlModels models;
  std::int64_t step = 0;
  RlCheckpoint resumed;
};

PolicyNet load_explorer(const RlConfig& config) {
  if (!std::filesystem::is_regular_file(config.intrinsic.transfer_from)) {
    throw ConfigError("intrinsic.transfer_from: no such file: " + config.intrinsic.transfer_from +
                      " (pre-train the explorer first, e.g. with training/configs/rl_cbet_explore.json)");
  }
  RlCheckpoint explorer = load_rl_checkpoint(config.intrinsic.transfer_from);
  if (explorer.config.method != Method::Cbet || explorer.config.intrinsic.extrinsic) {
    throw ConfigError("intrinsic.transfer_from: " + config.intrinsic.transfer_from + " is not a C-BET pre-training run (method cbet, intrinsic.extrinsic false)");
  }
  if (explorer.config.net.hidden != config.net.hidden || explorer.config.net.conv_channels != config.net.conv_channels) {
    throw ConfigError("intrinsic.transfer_from: the explorer's net differs from this run's \"net\" section");
  }
  for (auto& p : explorer.models.policy->parameters()) p.set_requires_grad(false);
  explorer.models.policy->eval();
  return explorer.models.policy;
}

Start start_run(const RlRequest& request, const std::string& checkpoint_path) {
  Start s;
  if (request.run.resume) {
    if (!request.config_path.empty()) throw UsageError("--config: a resumed run keeps the config it was started with");
    if (request.seed) throw UsageError("--seed: a resumed run keeps the seed it was started with");
    if (!request.transfer_from.empty()) throw UsageError("a resumed run keeps the explorer it was started with");
    s.resumed = load_rl_checkpoint(checkpoint_path);
    s.config = s.resumed.config;
    if (request.method && *request.method != s.config.method) {
      throw UsageError(std::string("--method ") + method_name(*request.method) + ": the run in the checkpoint trains " + method_name(s.config.method));
    }
    s.models = s.resumed.models;
    s.step = s.resumed.step;
  } else {
    if (!request.method) throw UsageError("name the method with --method count|rnd|icm|cbet");
    s.config = load_rl_config(request.config_path, *request.method);
    if (request.seed) s.config.learner.seed = *request.seed;
    if (!request.transfer_from.empty()) {
      if (s.config.method != Method::Cbet || s.config.intrinsic.transfer_from.empty()) {
        throw ConfigError("a transfer explorer is for a C-BET transfer config (one with intrinsic.transfer_from)");
      }
      s.config.intrinsic.transfer_from = request.transfer_from;
    }
    torch::manual_seed(s.config.learner.seed);
    s.models = make_models(s.config);
    if (!s.config.intrinsic.transfer_from.empty()) s.models.explorer = load_explorer(s.config);
  }
  if (request.updates > 0) s.config.learner.updates = request.updates;
  if (request.minutes >= 0.0) s.config.learner.minutes = request.minutes;
  s.config.validate();
  return s;
}

void set_learning_rate(torch::optim::Optimizer& optimizer, double lr) {
  for (auto& group : optimizer.param_groups()) static_cast<torch::optim::RMSpropOptions&>(group.options()).lr(lr);
}

class Learner {
 public:
  explicit Learner(Start& start)
      : config_(start.config),
        models_(start.models),
        step_(start.step),
        actor_(config_, derive_seed(config_.learner.seed, static_cast<std::uint64_t>(start.step) * 2 + 1)),
        optimizer_(models_.policy->parameters(), torch::optim::RMSpropOptions(config_.learner.learning_rate)
                                                     .alpha(config_.learner.rmsprop_alpha)
                                                     .eps(config_.learner.rmsprop_eps)) {
    if (models_.bonus) {
      bonus_optimizer_ = std::make_unique<torch::optim::RMSprop>(
          models_.bonus->trained_parameters(),
          torch::optim::RMSpropOptions(config_.intrinsic.embedding_learning_rate).alpha(config_.learner.rmsprop_alpha).eps(config_.learner.rmsprop_eps));
    }
  }

  RlOptimizers optimizers() { return {&optimizer_, bonus_optimizer_.get()}; }
  Actor& actor() { return actor_; }
  std::int64_t& step() { return step_; }
  RlModels& models() { return models_; }
  nlohmann::json train_step(std::int64_t at);

 private:
  torch::Tensor rewards(const Rollout& rollout) const;

  RlConfig& config_;
  RlModels& models_;
  std::int64_t step_;
  Actor actor_;
  torch::optim::RMSprop optimizer_;
  std::unique_ptr<torch::optim::RMSprop> bonus_optimizer_;
};

torch::Tensor Learner::rewards(const Rollout& rollout) const {
  torch::Tensor r = config_.intrinsic_coefficient() * rollout.bonus;
  if (!config_.intrinsic.transfer_from.empty()) r = torch::zeros_like(r);  // the transfer learns from the task alone
  if (config_.intrinsic.extrinsic) r = r + rollout.extrinsic;
  return r.clamp(-config_.learner.reward_clip, config_.learner.reward_clip);
}

nlohmann::json Learner::train_step(std::int64_t at) {
  const LearnerConfig& l = config_.learner;
  const double frames = static_cast<double>(at) * static_cast<double>(config_.frames_per_update());
  const double lr = l.learning_rate * std::max(0.0, 1.0 - frames / l.lr_decay_frames);
  set_learning_rate(optimizer_, lr);
  EpisodeStats stats;
  PolicyNet* explorer = models_.explorer ? &models_.explorer : nullptr;
  Rollout rollout = actor_.collect(models_.policy, explorer, stats);
  nlohmann::json terms = nlohmann::json::object();
  torch::Tensor bonus_loss;
  if (models_.bonus) {
    BonusOutput b = models_.bonus->score(rollout);
    rollout.bonus = b.bonus;
    bonus_loss = b.loss;
    terms.update(b.terms);
  }
  const torch::Tensor reward = rewards(rollout);
  const PolicyUnroll out = models_.policy->unroll(rollout.views, rollout.ended, rollout.initial);
  const int64_t steps = l.unroll;
  torch::Tensor logits = out.logits.slice(0, 0, steps);
  if (explorer != nullptr) logits = logits + rollout.explorer_logits;
  const torch::Tensor values = out.baseline.slice(0, 0, steps);
  // The rollout's own logits would give the same ratios: the actor ran these weights.
  const torch::Tensor log_rhos = torch::zeros_like(reward);
  const VtraceReturns returns = vtrace(log_rhos, (1.0 - rollout.ended) * l.discount, reward, values.detach(), out.baseline[steps].detach());
  const ImpalaLoss loss = impala_loss(logits, rollout.actions, returns, values, l.baseline_cost, l.entropy_cost);
  torch::Tensor total = loss.total;
  if (bonus_loss.defined()) total = total + bonus_loss;
  if (!std::isfinite(total.item<double>())) throw Error("training diverged at update " + std::to_string(at) + " (loss is not finite)");
  optimizer_.zero_grad();
  if (bonus_optimizer_) bonus_optimizer_->zero_grad();
  total.backward();
  torch::nn::utils::clip_grad_norm_(models_.policy->parameters(), l.grad_clip);
  optimizer_.step();
  if (bonus_optimizer_) {
    torch::nn::utils::clip_grad_norm_(models_.bonus->trained_parameters(), l.grad_clip);
    bonus_optimizer_->step();
  }
  terms["loss"] = total.item<double>();
  terms["policy_loss"] = loss.policy.item<double>();
  terms["baseline_loss"] = loss.baseline.item<double>();
  terms["entropy_loss"] = loss.entropy.item<double>();
  terms["bonus"] = rollout.bonus.mean().item<double>();
  terms["extrinsic_reward"] = rollout.extrinsic.mean().item<double>();
  terms["learning_rate"] = lr;
  terms["episodes"] = stats.episodes;
  terms["goals"] = stats.goals;
  terms["return_sum"] = stats.return_sum;
  terms["length_sum"] = stats.length_sum;
  return terms;
}

// RUN/validation.json: the last validation, bound to final.pt's bytes and step, as `haif export
// rl` requires (the world models' cards are bound the same way to their evaluations).
void write_bound_validation(const std::string& run_dir, std::int64_t step, const nlohmann::json& validation, const RlConfig& config,
                            double trained_seconds) {
  nlohmann::json bound = validation;
  bound["checkpoint"] = run_dir + "/final.pt";
  bound["checkpoint_sha256"] = sha256_file_hex(run_dir + "/final.pt");
  bound["checkpoint_step"] = step;
  bound["frames"] = step * config.frames_per_update();
  bound["trained_seconds"] = trained_seconds;
  bound["validation"] = config.to_json()["validation"];
  write_file_atomic(run_dir + "/validation.json", bound.dump(2) + "\n");
}

}  // namespace

training::RunResult train_rl(const RlRequest& request) {
  const training::RunOptions& options = request.run;
  if (options.threads < 1) throw UsageError("--threads must be >= 1");
  torch::set_num_threads(options.threads);
  at::globalContext().setFlushDenormal(true);
  const auto begin = Clock::now();
  const std::string checkpoint_path = options.run_dir + "/checkpoint.pt";
  const std::string metrics_path = options.run_dir + "/metrics.jsonl";
  training::RunFolderClaim claim(options.run_dir, options.resume);
  Start start = start_run(request, checkpoint_path);
  Learner learner(start);
  if (options.resume) {
    restore_rl_optimizers(start.resumed, learner.optimizers(), checkpoint_path);
    torch::serialize::InputArchive actor_state;
    if (start.resumed.archive->try_read("actor", actor_state)) {
      learner.actor().restore(actor_state, checkpoint_path);
    } else {
      spdlog::warn("{}: a checkpoint without the actor's state (written before haif kept it): the resumed run's environments start "
                   "new episodes and its counts start empty, so it differs from an uninterrupted run", checkpoint_path);
    }
  }
  claim.take(start.step);

  nlohmann::json run = {{"kind", "rl"}, {"method", method_name(start.config.method)}, {"config", start.config.to_json()},
                        {"threads", options.threads}};
  double trained_seconds = options.resume ? start.resumed.run.value("trained_seconds", 0.0) : 0.0;
  training::RunResult result;
  result.last_validation = options.resume ? start.resumed.run.value("validation", nlohmann::json::object()) : nlohmann::json::object();
  PolicyNet* explorer = start.models.explorer ? &start.models.explorer : nullptr;
  std::int64_t validated_at = -1;
  auto validate = [&](std::int64_t at) {
    // The loop validates once more at its end; at a step just validated that would repeat the record.
    if (at == validated_at) return;
    validated_at = at;
    nlohmann::json terms = validate_policy(start.models.policy, explorer, start.config.validation, derive_seed(start.config.learner.seed, 7));
    result.last_validation = terms;
    training::append_validation(metrics_path, terms, at);
  };
  auto save = [&](const std::string& path, bool with_optimizer) {
    run["trained_seconds"] = trained_seconds;
    run["frames"] = learner.step() * start.config.frames_per_update();
    run["validation"] = result.last_validation;
    if (!with_optimizer) {
      save_rl_checkpoint(path, start.config, start.models, RlOptimizers{}, learner.step(), run);
      return;
    }
    torch::serialize::OutputArchive actor_state;
    learner.actor().save(actor_state);
    save_rl_checkpoint(path, start.config, start.models, learner.optimizers(), learner.step(), run, &actor_state);
  };
  training::LoopSchedule schedule;
  schedule.steps = start.config.learner.updates;
  schedule.minutes = start.config.learner.minutes;
  schedule.rows_per_step = static_cast<int>(start.config.frames_per_update());
  schedule.log_every = start.config.learner.log_every;
  schedule.validate_every = start.config.learner.validate_every;
  schedule.checkpoint_every = start.config.learner.checkpoint_every;
  schedule.label = "train rl";
  schedule.rate_key = "frames_per_s";
  schedule.metrics_path = metrics_path;
  schedule.progress = options.progress;
  training::run_training_loop(schedule, learner.step(), trained_seconds, [&](std::int64_t at) { return learner.train_step(at); }, validate,
                              [&] { save(checkpoint_path, true); }, std::filesystem::exists(checkpoint_path),
                              std::filesystem::exists(options.run_dir + "/final.pt"));
  save(options.run_dir + "/final.pt", false);
  write_bound_validation(options.run_dir, learner.step(), result.last_validation, start.config, trained_seconds);
  write_curves(metrics_path, options.run_dir + "/curves.csv", start.config.frames_per_update());
  result.step = learner.step();
  result.seconds = std::chrono::duration<double>(Clock::now() - begin).count();
  return result;
}

}  // namespace haif::rl
