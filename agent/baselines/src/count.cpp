#include "haif/baselines/count.hpp"

#include <cstdint>
#include <limits>

namespace haif::baselines {
namespace {

// Shifted as unsigned: a negative y shifted left is undefined behaviour (UBSan found it); the
// bits, and so the keys, are the same as before.
long cell_key(int x, int y) {
  return static_cast<long>(static_cast<std::uint64_t>(static_cast<long>(y)) << 20) ^ static_cast<long>(x + (1 << 19));
}

}  // namespace

int CountAgent::visits(int x, int y) const {
  const auto it = visits_.find(cell_key(x, y));
  return it == visits_.end() ? 0 : it->second;
}

agent::StepOutput CountAgent::explore_action(const env::Observation& observation, const env::Pose& pose) {
  // Count a cell once per arrival, not once per turn made on it.
  if (visits_.empty() || observation.motion.forward == 1) ++visits_[cell_key(pose.x, pose.y)];

  int best = std::numeric_limits<int>::max();
  int choices[4];
  int n = 0;
  for (int dir = 0; dir < 4; ++dir) {
    const env::Vec2 d = env::direction_vector(dir);
    const int x = pose.x + d.x, y = pose.y + d.y;
    const Occupancy o = map().at(x, y);
    if (o == Occupancy::Blocked) continue;
    const int v = visits(x, y);
    if (v < best) {
      best = v;
      n = 0;
    }
    if (v == best) choices[n++] = dir;
  }
  if (n == 0) return agent::StepOutput{env::Action::TurnRight, false, nullptr};
  // Among equally visited cells the one ahead costs no turn.
  int dir = choices[rng().uniform_int(0, n - 1)];
  for (int k = 0; k < n; ++k) {
    if (choices[k] == pose.dir) dir = pose.dir;
  }
  const int turn = (dir - pose.dir + 4) & 3;
  if (turn == 0) return agent::StepOutput{env::Action::Forward, false, nullptr};
  if (turn == 1) return agent::StepOutput{env::Action::TurnRight, false, nullptr};
  if (turn == 3) return agent::StepOutput{env::Action::TurnLeft, false, nullptr};
  return agent::StepOutput{rng().bernoulli(0.5) ? env::Action::TurnLeft : env::Action::TurnRight, false, nullptr};
}

}  // namespace haif::baselines
