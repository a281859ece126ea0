#include "relocation/relocation.hpp"

#include <map>

#include "relocation/map_relocation.hpp"
#include "relocation/place_model_relocation.hpp"
#include "step_record.hpp"

namespace haif::active {
std::unique_ptr<Relocation> Relocation::make(const AgentConfig& config) {
  if (config.map_relocation()) return std::make_unique<MapRelocation>(config);
  return std::make_unique<PlaceModelRelocation>(config);
}

void Relocation::reset() {
  pending_ = false;
  rechecks_left_ = 0;
  hypotheses_.clear();
}

void Relocation::moved() {
  pending_ = true;
  rechecks_left_ = relocation_.max_rechecks;
}

DoubtStep Relocation::step(const RelocationScene& scene, const LostView& view) {
  if (pending_) {
    pending_ = false;
    begin(scene, view);
  } else {
    hypotheses_.follow(view.executed, view.collided, view.rgb, scene.places, config_.boundary_error);
    if (view.collided) bumped(scene);
  }
  weigh_by_map(scene, view);
  if (std::optional<DoubtAction> action = next_action(scene, view)) return *action;
  return hypotheses_.settle(scene.places);
}

void Relocation::weigh_by_map(const RelocationScene& scene, const LostView& view) {
  if (relocation_.map_evidence <= 0.0 || !hypotheses_.active()) return;
  hypotheses_.add_evidence([&](const Hypothesis& h) { return relocation_.map_evidence * map_disagreement(scene, view.objects, view.colours, h); });
}

double Relocation::share_contradicted(const MapMatcher& matcher, const std::array<env::Object, 49>& objects, const ViewColours& colours,
                                      const env::Pose& pose, int* compared) const {
  const MapAgreement a = matcher.compare(objects, colours, pose);
  *compared = a.compared;
  return a.compared == 0 ? relocation_.new_place_disagreement : static_cast<double>(a.contradicted) / a.compared;
}

double Relocation::map_disagreement(const RelocationScene& scene, const std::array<env::Object, 49>& objects, const ViewColours& colours,
                                    const Hypothesis& h) const {
  if (!h.in_map()) return relocation_.new_place_disagreement;
  int compared = 0;
  const double share = share_contradicted(matcher(scene, relocation_), objects, colours, h.map_pose(scene.places), &compared);
  // A view of nothing the map knows says nothing against a pose; the place-model relocation
  // counts it as a new place's.
  return compared == 0 && config_.map_relocation() ? 0.0 : share;
}

std::optional<double> Relocation::recheck(const RelocationScene& scene, const std::array<env::Object, 49>& objects, const ViewColours& colours,
                                          const env::Pose& pose) {
  if (rechecks_left_ <= 0 || relocation_.recheck <= 0.0) return std::nullopt;
  // A settled relocation the map contradicts (walls, doors or floor colour where the map
  // remembers otherwise) was a look-alike room.
  int compared = 0;
  const double share = share_contradicted(matcher(scene, relocation_), objects, colours, pose, &compared);
  if (compared < relocation_.recheck_min_cells || share <= relocation_.recheck) return std::nullopt;
  --rechecks_left_;
  pending_ = true;
  return share;
}

nlohmann::json Relocation::describe(const RelocationScene& scene, const LostView& view) const {
  nlohmann::json hypotheses = nlohmann::json::array();
  std::map<int, double> by_place;
  for (const Hypothesis& h : hypotheses_.all()) {
    by_place[h.place] += h.probability;
    nlohmann::json record = {{"place", h.place}, {"x", h.pose.x}, {"y", h.pose.y}, {"dir", h.pose.dir}, {"p", round4(h.probability)}};
    if (h.in_map()) {
      const env::Pose m = h.map_pose(scene.places);
      record["map"] = {m.x, m.y, m.dir};
      record["map_disagreement"] = round4(map_disagreement(scene, view.objects, view.colours, h));
    }
    hypotheses.push_back(std::move(record));
  }
  nlohmann::json probabilities = nlohmann::json::object();
  for (const auto& [place, p] : by_place) probabilities[std::to_string(place)] = round4(p);
  return {{"hypotheses", std::move(hypotheses)},
          {"place_probabilities", std::move(probabilities)},
          {"place", hypotheses_.empty() ? -1 : hypotheses_.best().place}};
}

}  // namespace haif::active
