#pragma once
// The paper's published results (paper.tex), shown in the report beside ours and marked
// "as reported": we did not re-run these learned baselines.
#include <map>
#include <string>
#include <vector>

namespace haif::eval {

struct PublishedColumn {
  std::string model;
  std::map<std::string, double> success_percent;  // configuration ("3x3") or "all" -> %
};

// Table "explo_success_rate": exploration success (>= 90 % of the observable cells) per
// configuration, for ours (the paper's haif), C-BET, RND, Curiosity, Count.
const std::vector<PublishedColumn>& published_exploration();
// Table "global_success_rate_goal": goal success over all configurations ("all"), for Oracle,
// Ours, C-BET, RND, Curiosity, Ours with prior, DreamerV3, Count.
const std::vector<PublishedColumn>& published_goal();

}  // namespace haif::eval
