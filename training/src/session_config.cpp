#include "haif/training/session_config.hpp"

namespace haif::training {

void SessionConfig::apply_budget(const TrainRequest& request) {
  if (request.steps > 0) steps = request.steps;
  if (request.minutes >= 0.0) minutes = request.minutes;
}

void SessionConfig::validate_session() const {
  require_config(steps >= 1, "train.steps", "must be >= 1");
  require_config(minutes >= 0.0, "train.minutes", "must be >= 0");
  require_config(batch >= 1 && batch <= 4096, "train.batch", "must be in 1..4096");
  require_config(learning_rate > 0.0 && learning_rate < 1.0, "train.learning_rate", "must be in (0, 1)");
  require_config(validation_batches >= 1, "train.validation_batches", "must be >= 1");
  require_config(validate_every >= 1 && checkpoint_every >= 1 && log_every >= 1, "train.*_every", "intervals must be >= 1");
}

void SessionConfig::read_session(ConfigReader& r) {
  r.read("steps", steps);
  r.read("minutes", minutes);
  r.read("batch", batch);
  r.read("learning_rate", learning_rate);
  r.read("amsgrad", amsgrad);
  r.read("validation_batches", validation_batches);
  r.read("validate_every", validate_every);
  r.read("checkpoint_every", checkpoint_every);
  r.read("log_every", log_every);
  r.read("seed", seed);
}

void SessionConfig::write_session(nlohmann::json& out) const {
  out["steps"] = steps;
  out["minutes"] = minutes;
  out["batch"] = batch;
  out["learning_rate"] = learning_rate;
  out["amsgrad"] = amsgrad;
  out["validation_batches"] = validation_batches;
  out["validate_every"] = validate_every;
  out["checkpoint_every"] = checkpoint_every;
  out["log_every"] = log_every;
  out["seed"] = seed;
}

}  // namespace haif::training
