#pragma once
// The rest of a chosen policy, executed without planning again unless something unexpected
// happens, and the decision that chose it (recorded again on each of its steps). A commitment
// ends on a surprise (a real collision, a place transition the prediction error found, a newly
// decoded goal) or before a forward step into a cell the world does not let it enter.
#include <functional>
#include <optional>
#include <string>

#include "candidates.hpp"

namespace haif::active {

// The decision a commitment goes on with, as each of its steps records it.
struct CommittedDecision {
  std::string policy;  // F/L/R
  CandidateKind kind = CandidateKind::Local;
  double free_energy = 0.0;
  double info_gain = 0.0;              // the W1 gain it was chosen by
  std::optional<double> map_gain;      // the occupancy map's gain, where the world keeps one
};

class Commitment {
 public:
  // `chosen` was drawn and its first action taken; `steps` of it (the first included) are
  // executed before planning again.
  void begin(const Candidate& chosen, int steps, CommittedDecision decision);
  // The next committed action at `pose`, or nullopt (and the commitment over) when nothing is
  // left, something surprised the agent or a forward step would enter a cell `enterable` refuses.
  std::optional<env::Action> next(const env::Pose& pose, bool surprised, const std::function<bool(int, int)>& enterable);
  void clear() { *this = Commitment{}; }
  bool active() const { return !rest_.empty() && left_ > 0; }
  const CommittedDecision& decision() const { return decision_; }

 private:
  Policy rest_;
  int left_ = 0;
  CommittedDecision decision_;
};

}  // namespace haif::active
