#include "relocation/hypotheses.hpp"

#include <algorithm>
#include <cmath>

#include "policies.hpp"

namespace haif::active {
namespace {

// Hypotheses below this probability are pruned (REFERENCE.md §9): each costs a prediction per
// step, and at this weight one never comes back to win.
constexpr double kNegligible = 1e-3;

}  // namespace

void add_remembered(std::vector<Hypothesis>& out, int place, const std::vector<models::PoseMatch>& matches) {
  for (const models::PoseMatch& match : matches) {
    Hypothesis h;
    h.kind = HypothesisKind::Remembered;
    h.place = place;
    h.pose = match.pose;
    h.summed_error = match.error;
    out.push_back(h);
  }
}

void Hypotheses::start(std::vector<Hypothesis> hypotheses, Pruning pruning, double new_place_error) {
  active_ = true;
  pruning_ = pruning;
  steps_ = 0;
  hypotheses_ = std::move(hypotheses);
  Hypothesis new_map;
  new_map.summed_error = new_place_error;
  hypotheses_.push_back(new_map);
  normalise();
}

void Hypotheses::follow(env::Action executed, bool collided, const std::uint8_t* rgb, const Places& places, double new_place_error) {
  ++steps_;
  const bool moved = !(executed == env::Action::Forward && collided);
  for (Hypothesis& h : hypotheses_) {
    if (h.kind != HypothesisKind::Remembered) {
      if (h.kind == HypothesisKind::NewPlaceInMap && moved) h.pose = advance(h.pose, executed);
      h.summed_error += new_place_error;
      continue;
    }
    if (moved) h.pose = advance(h.pose, executed);
    h.summed_error += places.model().prediction_error(places.place(h.place).belief, rgb, h.pose);
  }
  normalise();
}

void Hypotheses::add_evidence(const std::function<double(const Hypothesis&)>& extra_error) {
  for (Hypothesis& h : hypotheses_) {
    const double e = extra_error(h);
    h.summed_error += e;
    h.map_score += e;
  }
  normalise();
}

void Hypotheses::normalise() {
  double best = 1e300;
  for (const Hypothesis& h : hypotheses_) best = std::min(best, h.summed_error);
  double total = 0.0;
  for (Hypothesis& h : hypotheses_) total += h.probability = std::exp(-(h.summed_error - best) / config_.temperature);
  for (Hypothesis& h : hypotheses_) h.probability /= total;
  // With candidates from the map, only the map's evidence prunes: the place model's errors make
  // it confident between look-alike rooms, and a pose dropped can never come back.
  if (pruning_ == Pruning::ByMapEvidence) {
    double least = 1e300;
    for (const Hypothesis& h : hypotheses_) least = std::min(least, h.map_score);
    hypotheses_.erase(std::remove_if(hypotheses_.begin(), hypotheses_.end(), [&](const Hypothesis& h) { return h.map_score > least + config_.margin; }),
                      hypotheses_.end());
    total = 0.0;
    for (const Hypothesis& h : hypotheses_) total += h.probability;
    for (Hypothesis& h : hypotheses_) h.probability /= total;
  } else {
    hypotheses_.erase(std::remove_if(hypotheses_.begin(), hypotheses_.end(), [](const Hypothesis& h) { return h.probability < kNegligible; }),
                      hypotheses_.end());
  }
  std::stable_sort(hypotheses_.begin(), hypotheses_.end(), [](const Hypothesis& a, const Hypothesis& b) { return a.probability > b.probability; });
}

Settlement Hypotheses::settle(Places& places) {
  active_ = false;
  Settlement s;
  if (hypotheses_.empty()) return s;  // nothing left to join: a new map
  const Hypothesis best = hypotheses_.front();
  s.kind = best.kind;
  if (best.kind == HypothesisKind::Remembered) {
    s.place = best.place;
    s.map_pose = places.map_pose(best.place, best.pose);
    places.enter(best.place);
  } else if (best.kind == HypothesisKind::NewPlaceInMap) {
    s.map_pose = best.pose;
    s.place = places.begin_place(best.pose);
  }
  hypotheses_.clear();
  return s;
}

void Hypotheses::clear() {
  active_ = false;
  steps_ = 0;
  hypotheses_.clear();
}

}  // namespace haif::active
