#include "relocation/place_model_relocation.hpp"

namespace haif::active {
namespace {

// Hypotheses whose predictions G_doubt compares: one prediction each per candidate action and
// step, and past the few most probable ones the weights are negligible.
constexpr int kDoubtHypotheses = 6;
// Cells within this distance of a cell a place was lived in are asked of that place.
constexpr int kNearCells = 2;

double mse(const float* a, const float* b, std::size_t n) {
  double s = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const double d = static_cast<double>(a[k]) - b[k];
    s += d * d;
  }
  return s / static_cast<double>(n);
}

}  // namespace

void PlaceModelRelocation::begin(const RelocationScene& scene, const LostView& view) {
  const Places& places = scene.places;
  std::vector<Hypothesis> hypotheses;
  for (int p = 0; p < places.size(); ++p) {
    std::vector<env::Pose> candidates;
    for (const auto& [x, y] : scene.free_cells) {
      bool near = false;
      for (int dx = -kNearCells; dx <= kNearCells && !near; ++dx)
        for (int dy = -kNearCells; dy <= kNearCells && !near; ++dy) near = places.owner(x + dx, y + dy) == p;
      if (!near) continue;
      for (int dir = 0; dir < 4; ++dir) candidates.push_back(places.local(p, env::Pose{x, y, dir}));
    }
    if (candidates.empty()) continue;
    add_remembered(hypotheses, p, places.model().best_matching_poses(places.place(p).belief, view.rgb, candidates, relocation_.poses_per_place));
  }
  hypotheses_.start(std::move(hypotheses), Hypotheses::Pruning::ByProbability, config_.boundary_error);
}

std::optional<DoubtAction> PlaceModelRelocation::next_action(const RelocationScene& scene, const LostView&) {
  if (!hypotheses_.empty()) {
    const bool confident = hypotheses_.best().probability >= relocation_.confidence;
    if (confident || hypotheses_.steps() >= relocation_.max_steps) return std::nullopt;
  }
  std::vector<env::Action> actions = {env::Action::Forward, env::Action::TurnLeft, env::Action::TurnRight};
  if (scene.forward_blocked()) actions.erase(actions.begin());
  DoubtAction out;
  double best = 1e300;
  for (env::Action a : actions) {
    const double g = doubt_free_energy(scene.places, a);
    if (g < best) best = g, out.action = a;
  }
  out.free_energy = best;
  return out;
}

double PlaceModelRelocation::doubt_free_energy(const Places& places, env::Action action) const {
  // The action whose outcome the hypotheses disagree on most resolves the doubt fastest.
  std::vector<std::vector<float>> views;
  std::vector<double> weights;
  for (const Hypothesis& h : hypotheses_.all()) {
    if (h.kind != HypothesisKind::Remembered) continue;
    if (static_cast<int>(views.size()) == kDoubtHypotheses) break;
    views.push_back(places.model().predict(places.place(h.place).belief, {advance(h.pose, action)}));
    weights.push_back(h.probability);
  }
  if (views.size() < 2) return 0.0;
  const std::size_t n = views.front().size();
  double total = 0.0;
  for (double w : weights) total += w;
  std::vector<float> mean(n, 0.0f);
  for (std::size_t h = 0; h < views.size(); ++h)
    for (std::size_t k = 0; k < n; ++k) mean[k] += static_cast<float>(weights[h] / total) * views[h][k];
  double spread = 0.0;
  for (std::size_t h = 0; h < views.size(); ++h) spread += weights[h] / total * mse(views[h].data(), mean.data(), n);
  return -spread;
}

}  // namespace haif::active
