#pragma once
// One evaluation episode: an agent in one maze under one suite's protocol, scored from the
// environment's ground truth (which the agent never sees). The result is one JSON object, the
// line the harness appends to episodes.jsonl; the fields are listed in docs/EVALUATION.md.
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "haif/agent/factory.hpp"
#include "haif/eval/suite.hpp"

namespace haif::eval {

struct EpisodeSpec {
  std::string agent;
  Suite suite = Suite::Exploration;
  MazeSource maze;
  std::uint64_t seed = 0;
  int curve_stride = 10;      // coverage curve sample spacing, in steps
  bool record_steps = false;  // fill EpisodeOutcome::steps (one JSON object per step)
  nlohmann::json agent_options = nlohmann::json::object();
  std::string variant;  // options_variant(agent_options), part of the key and the agent label
  // What the agent gets is perturbed (docs/ROBUSTNESS.md); part of the key (config_label) and
  // recorded as "perturb". The oracle, which reads the environment, is not affected.
  perturb::PerturbSpec perturb;
};

struct EpisodeOutcome {
  nlohmann::json result;             // the episodes.jsonl line
  std::vector<nlohmann::json> steps;  // per step, when asked: pose, room, coverage, diagnostics
};

// Never throws for a failing agent: its exception becomes failure "error". Throws Error only
// for a maze that cannot be built.
EpisodeOutcome run_episode(const EpisodeSpec& spec, const agent::AgentFactory& factory);

}  // namespace haif::eval
