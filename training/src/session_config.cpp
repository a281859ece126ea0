#include "haif/training/session_config.hpp"

#include "haif/core/knobs.hpp"

namespace haif::training {
namespace {

// The field table of the keys every trainer shares (section "train").
template <class Config, class Visit>
void for_each_session_knob(Config& c, Visit&& visit) {
  visit("steps", c.steps, knobs::at_least(1, "must be >= 1"));
  visit("minutes", c.minutes, knobs::at_least(0, "must be >= 0"));
  visit("batch", c.batch, knobs::closed(1, 4096, "must be in 1..4096"));
  visit("learning_rate", c.learning_rate, knobs::open(0, 1, "must be in (0, 1)"));
  visit("amsgrad", c.amsgrad, knobs::anything());
  visit("validation_batches", c.validation_batches, knobs::at_least(1, "must be >= 1"));
  visit("validate_every", c.validate_every, knobs::at_least(1, "must be >= 1"));
  visit("checkpoint_every", c.checkpoint_every, knobs::at_least(1, "must be >= 1"));
  visit("log_every", c.log_every, knobs::at_least(1, "must be >= 1"));
  visit("seed", c.seed, knobs::anything());
}

}  // namespace

void SessionConfig::apply_budget(const TrainRequest& request) {
  if (request.steps > 0) steps = request.steps;
  if (request.minutes >= 0.0) minutes = request.minutes;
}

void SessionConfig::validate_session() const { for_each_session_knob(*this, knobs::Checker{"train."}); }

void SessionConfig::read_session(ConfigReader& r) {
  // The trainer's own keys follow in the same reader, whose finish() rejects the rest.
  for_each_session_knob(*this, [&r](const char* key, auto& value, const knobs::Rule&) { r.read(key, value); });
}

void SessionConfig::write_session(nlohmann::json& out) const { for_each_session_knob(*this, knobs::Writer{out}); }

}  // namespace haif::training
