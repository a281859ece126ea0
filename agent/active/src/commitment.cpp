#include "commitment.hpp"

namespace haif::active {

void Commitment::begin(const Candidate& chosen, int steps, CommittedDecision decision) {
  rest_.assign(chosen.actions.begin() + 1, chosen.actions.end());
  left_ = steps - 1;
  decision_ = std::move(decision);
}

std::optional<env::Action> Commitment::next(const env::Pose& pose, bool surprised, const std::function<bool(int, int)>& enterable) {
  if (active() && !surprised) {
    const env::Action action = rest_.front();
    const env::Pose ahead = advance(pose, env::Action::Forward);
    if (action != env::Action::Forward || enterable(ahead.x, ahead.y)) {
      rest_.erase(rest_.begin());
      --left_;
      return action;
    }
  }
  clear();
  return std::nullopt;
}

}  // namespace haif::active
