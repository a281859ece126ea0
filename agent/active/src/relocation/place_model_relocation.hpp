#pragma once
// Relocation by the place model, as the authors' code (relocation.method "place_model"): the
// hypotheses are each remembered place's best-matching poses over the known free cells near it
// (relocation.poses_per_place), pruned below P 1e-3; the action is the one whose predicted views
// the hypotheses disagree on most (G_doubt), and the doubt settles once one hypothesis reaches
// relocation.confidence or relocation.max_steps are spent.
#include "relocation/relocation.hpp"

namespace haif::active {

class PlaceModelRelocation : public Relocation {
 public:
  explicit PlaceModelRelocation(const AgentConfig& config) : Relocation(config) {}

  // G_doubt of `action`: minus the probability-weighted spread of the predicted views of the most
  // probable remembered-place hypotheses after it (0 with fewer than two of them).
  double doubt_free_energy(const Places& places, env::Action action) const;

 protected:
  void begin(const RelocationScene& scene, const LostView& view) override;
  // A bump leaves every hypothesis where it was; the place model's error on the view says the rest.
  void bumped(const RelocationScene&) override {}
  std::optional<DoubtAction> next_action(const RelocationScene& scene, const LostView& view) override;
};

}  // namespace haif::active
