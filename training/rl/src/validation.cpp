#include "validation.hpp"

#include <cmath>
#include <cstring>
#include <memory>
#include <vector>

#include "haif/core/rng.hpp"
#include "haif/env/coverage.hpp"
#include "haif/env/environment.hpp"

namespace haif::rl {
namespace {

struct Episode {
  Episode(const env::MazeConfig& config, std::uint64_t seed)
      : environment(env::generate_maze(config, seed), env::RenderMode::SymbolicOnly),
        observable(environment.maze()),
        coverage(environment.maze(), observable) {
    environment.reset();
    coverage.update(environment.ground_truth());
  }
  env::Environment environment;
  env::ObservableCells observable;
  env::CoverageTracker coverage;
  bool running = true;
  bool reached = false;
  double reward = 0.0;
  int steps = 0;
};

int action_for(const float* logits, bool greedy, Rng& rng) { return greedy ? greedy_action(logits) : sample_action(logits, rng); }

}  // namespace

nlohmann::json validate_policy(PolicyNet& policy, PolicyNet* explorer, const ValidationConfig& config, std::uint64_t seed) {
  torch::NoGradGuard no_grad;
  env::MazeConfig maze;
  maze.rooms_rows = config.rows;
  maze.rooms_cols = config.cols;
  maze.room_tiles = config.room_size;
  maze.max_steps = config.max_steps;
  maze.validate();
  const int n = config.episodes;
  std::vector<std::unique_ptr<Episode>> episodes;
  for (int e = 0; e < n; ++e) episodes.push_back(std::make_unique<Episode>(maze, config.first_seed + static_cast<std::uint64_t>(e)));
  LstmState state = policy->initial_state(n), guide_state;
  if (explorer != nullptr) guide_state = (*explorer)->initial_state(n);
  Rng rng(seed);
  torch::Tensor views = torch::empty({n, 147}, torch::kUInt8);
  for (int running = n; running > 0;) {
    std::uint8_t* v = views.data_ptr<std::uint8_t>();
    for (int e = 0; e < n; ++e) std::memcpy(v + e * 147, episodes[e]->environment.observation().symbolic.data(), 147);
    PolicyStep out = policy->step(views, state);
    state = out.state;
    torch::Tensor logits = out.logits;
    if (explorer != nullptr) {
      PolicyStep guide = (*explorer)->step(views, guide_state);
      guide_state = guide.state;
      logits = logits + guide.logits;
    }
    logits = logits.contiguous();
    for (int e = 0; e < n; ++e) {
      Episode& ep = *episodes[e];
      if (!ep.running) continue;
      const env::Observation& obs = ep.environment.step(static_cast<env::Action>(action_for(logits.data_ptr<float>() + e * 4, config.greedy, rng)));
      ep.coverage.update(ep.environment.ground_truth());
      ep.reward += obs.reward;
      ep.steps = obs.step;
      if (obs.reward > 0.0 || obs.done) {
        ep.running = false;
        ep.reached = obs.reward > 0.0;
        --running;
      }
    }
  }
  double success = 0, reward = 0, steps = 0, coverage = 0, explored = 0;
  for (const auto& ep : episodes) {
    success += ep->reached;
    reward += ep->reward;
    steps += ep->steps;
    coverage += ep->coverage.fraction_seen();
    explored += ep->coverage.fraction_seen() >= 0.9;
  }
  return {{"episodes", n}, {"goal_success", success / n}, {"return", reward / n}, {"steps", steps / n},
          {"coverage", coverage / n}, {"explored_90", explored / n}};
}

}  // namespace haif::rl
