#pragma once
// The two things a decision can return: an action, or "my task is done".
#include "haif/agent/agent.hpp"

namespace haif::active {

inline agent::StepOutput act_by(env::Action action) {
  agent::StepOutput out;
  out.action = action;
  return out;
}

inline agent::StepOutput finish() {
  agent::StepOutput out;
  out.finished = true;
  return out;
}

}  // namespace haif::active
