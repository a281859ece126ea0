#include "haif/rl/train_rl.hpp"

#include <cmath>
#include <filesystem>
#include <memory>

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
#include "training_session.hpp"
#include "validation.hpp"
#include "vtrace.hpp"

namespace haif::rl {
namespace {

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
    if (!request.method) throw UsageError("name the method with --method count|rnd|icm|cbet|noveld|e3b");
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
  nlohmann::json train_step(std::int64_t at);

 private:
  torch::Tensor rewards(const Rollout& rollout) const;

  RlConfig& config_;
  RlModels& models_;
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

// One RL run on the trainers' skeleton: the learner's updates, greedy validation episodes, the
// actor's state in each checkpoint.
class RlSession final : public training::TrainingSession {
 public:
  RlSession(const RlRequest& request, const training::SessionPaths& paths)
      : start_(start_run(request, paths.checkpoint)), learner_(start_), metrics_path_(paths.metrics) {
    const bool resume = request.run.resume;
    if (resume) {
      restore_rl_optimizers(start_.resumed, learner_.optimizers(), paths.checkpoint);
      torch::serialize::InputArchive actor_state;
      if (start_.resumed.archive->try_read("actor", actor_state)) {
        learner_.actor().restore(actor_state, paths.checkpoint);
      } else {
        spdlog::warn("{}: a checkpoint without the actor's state (written before haif kept it): the resumed run's environments start "
                     "new episodes and its counts start empty, so it differs from an uninterrupted run", paths.checkpoint);
      }
    }
    step = start_.step;
    run_ = {{"kind", "rl"}, {"method", method_name(start_.config.method)}, {"config", start_.config.to_json()}, {"threads", request.run.threads}};
    trained_seconds = resume ? start_.resumed.run.value("trained_seconds", 0.0) : 0.0;
    last_validation = resume ? start_.resumed.run.value("validation", nlohmann::json::object()) : nlohmann::json::object();
  }

  training::LoopSchedule schedule() const override {
    const RlConfig& c = start_.config;
    training::LoopSchedule s;
    s.steps = c.learner.updates;
    s.minutes = c.learner.minutes;
    s.rows_per_step = static_cast<int>(c.frames_per_update());
    s.log_every = c.learner.log_every;
    s.validate_every = c.learner.validate_every;
    s.checkpoint_every = c.learner.checkpoint_every;
    s.label = "train rl";
    s.rate_key = "frames_per_s";
    return s;
  }

  nlohmann::json train_step(std::int64_t at) override { return learner_.train_step(at); }

  void validate(std::int64_t at) override {
    // The loop validates once more at its end; at a step just validated that would repeat the record.
    if (at == validated_at_) return;
    validated_at_ = at;
    PolicyNet* explorer = start_.models.explorer ? &start_.models.explorer : nullptr;
    nlohmann::json terms = validate_policy(start_.models.policy, explorer, start_.config.validation, derive_seed(start_.config.learner.seed, 7));
    last_validation = terms;
    training::append_validation(metrics_path_, terms, at);
  }

  void save(const std::string& path, bool with_optimizer) override {
    run_["trained_seconds"] = trained_seconds;
    run_["frames"] = step * start_.config.frames_per_update();
    run_["validation"] = last_validation;
    if (!with_optimizer) {
      save_rl_checkpoint(path, start_.config, start_.models, RlOptimizers{}, step, run_);
      return;
    }
    torch::serialize::OutputArchive actor_state;
    learner_.actor().save(actor_state);
    save_rl_checkpoint(path, start_.config, start_.models, learner_.optimizers(), step, run_, &actor_state);
  }

  void finish(const training::SessionPaths& paths) override {
    write_bound_validation(paths.run_dir, step, last_validation, start_.config, trained_seconds);
    write_curves(paths.metrics, paths.run_dir + "/curves.csv", start_.config.frames_per_update());
  }

 private:
  Start start_;
  Learner learner_;  // holds references into start_
  std::string metrics_path_;
  nlohmann::json run_;
  std::int64_t validated_at_ = -1;
};

}  // namespace

training::RunResult train_rl(const RlRequest& request) {
  return training::run_training_session(request.run, [&request](const training::SessionPaths& paths) -> std::unique_ptr<training::TrainingSession> {
    return std::make_unique<RlSession>(request, paths);
  });
}

}  // namespace haif::rl
