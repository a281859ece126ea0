#include "allocentric_terms.hpp"

#include <algorithm>
#include <map>
#include <tuple>


namespace haif::active {
namespace {

constexpr int kPrior = -1;

// Where each candidate's poses are asked: (place, slot in that place's batch), kPrior for the prior.
struct PoseQuestions {
  std::map<int, std::vector<env::Pose>> asked;  // place -> local poses
  std::vector<std::vector<std::pair<int, int>>> refs;  // per candidate, per pose
};

PoseQuestions pose_questions(const std::vector<Candidate>& candidates, const AllocentricScene& scene) {
  PoseQuestions q;
  q.refs.resize(candidates.size());
  std::map<int, std::map<std::tuple<int, int, int>, int>> index;
  const int current = scene.places.current();
  for (std::size_t c = 0; c < candidates.size(); ++c) {
    bool crossed_door = false;
    for (const env::Pose& p : candidates[c].poses) {
      if (scene.world.door(p.x, p.y)) crossed_door = true;
      int place = scene.places.owner(p.x, p.y);
      if (place < 0) place = crossed_door || scene.world.unreached(p.x, p.y) ? kPrior : current;
      if (place < 0) {
        q.refs[c].push_back({kPrior, 0});
        continue;
      }
      const env::Pose local = scene.places.local(place, p);
      auto& slots = index[place];
      const auto key = std::make_tuple(local.x, local.y, local.dir);
      auto it = slots.find(key);
      if (it == slots.end()) {
        it = slots.emplace(key, static_cast<int>(q.asked[place].size())).first;
        q.asked[place].push_back(local);
      }
      q.refs[c].push_back({place, it->second});
    }
  }
  return q;
}

}  // namespace

void score_allocentric(std::vector<Candidate>& candidates, const AllocentricScene& scene) {
  for (Candidate& c : candidates) {
    if (const std::optional<double> gain = scene.world.map_gain(c.poses)) c.terms.map_gain = *gain;
  }
  // Otherwise the model's evaluation would enter G with weight 0: ask it nothing.
  if (!scene.model_gain && scene.preference == nullptr) return;
  const PoseQuestions q = pose_questions(candidates, scene);
  std::map<int, models::PlaceEvaluation> evaluations;
  std::map<int, std::vector<char>> shows;
  for (const auto& [place, poses] : q.asked) {
    models::PlaceEvaluation e = scene.places.model().evaluate(scene.places.place(place).belief, poses);
    if (scene.preference != nullptr) {
      std::vector<char>& s = shows[place];
      s.resize(poses.size());
      for (std::size_t k = 0; k < poses.size(); ++k) s[k] = scene.preference->shown_in(e.views.data() + k * kViewFloats);
    }
    evaluations.emplace(place, std::move(e));
  }
  for (std::size_t c = 0; c < candidates.size(); ++c) {
    double gain = 0.0, preference = 0.0;
    for (const auto& [place, slot] : q.refs[c]) {
      if (place == kPrior) {
        gain += scene.prior_gain;
        continue;
      }
      const models::PlaceEvaluation& e = evaluations.at(place);
      gain += (scene.precision_gain ? e.precision_gain : e.info_gain)[static_cast<std::size_t>(slot)];
      if (scene.preference != nullptr && shows.at(place)[static_cast<std::size_t>(slot)]) preference += 1.0;
    }
    const double n = std::max<std::size_t>(q.refs[c].size(), 1);
    candidates[c].terms.allo_model_gain = gain / n;
    candidates[c].terms.allo_preference = preference / n;
  }
}

}  // namespace haif::active
