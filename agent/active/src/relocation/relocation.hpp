#pragma once
// The doubt after an unannounced move, in one place. The agent says when it was moved
// (`moved`); from the next view on, each step while lost goes through `step`, which starts or
// follows the hypotheses, weighs them by the occupancy map's evidence, and returns either the
// doubt's next action or where the doubt settled. After settling, `recheck` reopens the doubt when
// a view contradicts the map. Two implementations choose the hypotheses and the actions:
//   MapRelocation        (relocation.method "map", map_relocation.cpp): the occupancy map's poses,
//                        actions that tell them apart;
//   PlaceModelRelocation (relocation.method "place_model", place_model_relocation.cpp): the place
//                        model's best-matching poses, actions by G_doubt, as the authors' code.
#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <variant>

#include <nlohmann/json.hpp>

#include "haif/active/agent_config.hpp"
#include "haif/baselines/local_map.hpp"
#include "haif/env/observation.hpp"
#include "places.hpp"
#include "relocation/hypotheses.hpp"
#include "relocation/map_matcher.hpp"

namespace haif::active {

// The agent's memory that a doubt reads (and, on settling, its places).
struct RelocationScene {
  Places& places;
  const baselines::LocalMap& map;
  const FloorColours& floor_colours;
  const std::set<std::pair<int, int>>& free_cells;  // cells the views showed as floor, door or goal
  // The place a map pose belongs to: the one that stood there or claims its region; -1 if none.
  std::function<int(const env::Pose&)> place_of;
  // Whether the egocentric model (or a real bump) says a forward step is blocked now.
  std::function<bool()> forward_blocked;
};

// One view while lost.
struct LostView {
  const std::array<env::Object, 49>& objects;  // the world's reading of the cells, index i * 7 + j
  const ViewColours& colours;                  // and of their floor colours (World::colours)
  const std::uint8_t* rgb;                     // the view itself, for the place model
  env::Odometry odometry;
  env::Action executed;  // the action that led to this view
  bool collided;
};

// The doubt goes on with this action.
struct DoubtAction {
  env::Action action = env::Action::TurnLeft;
  Policy plan;                           // the separating policy's actions after this one (map)
  std::optional<double> separation;      // when that policy was chosen this step (map)
  std::optional<double> free_energy;     // G_doubt of the action (place model)
};

using DoubtStep = std::variant<DoubtAction, Settlement>;

class Relocation {
 public:
  static std::unique_ptr<Relocation> make(const AgentConfig& config);
  virtual ~Relocation() = default;

  // Forgets everything: a new episode.
  void reset();
  // An unannounced move: the next view starts a doubt, and settling may be rechecked again.
  void moved();
  bool lost() const { return pending_ || hypotheses_.active(); }
  const Hypotheses& hypotheses() const { return hypotheses_; }

  // One step while lost().
  DoubtStep step(const RelocationScene& scene, const LostView& view);
  // After settling: the contradicted share of this view at `pose`, when it is large enough to
  // reopen the doubt from the next view (which it then does); nullopt otherwise.
  std::optional<double> recheck(const RelocationScene& scene, const std::array<env::Object, 49>& objects, const ViewColours& colours,
                                const env::Pose& pose);

  // The map's evidence against `h` on this view: the contradicted share of the view's known
  // cells at its pose (new_place_disagreement for a new map, or when nothing there is known).
  double map_disagreement(const RelocationScene& scene, const std::array<env::Object, 49>& objects, const ViewColours& colours,
                          const Hypothesis& h) const;
  // The hypotheses as steps.jsonl records them, and their summed probability per place.
  nlohmann::json describe(const RelocationScene& scene, const LostView& view) const;

 protected:
  explicit Relocation(const AgentConfig& config) : config_(config), relocation_(config.relocation), hypotheses_(relocation_) {}

  // The hypotheses from the first view after the move.
  virtual void begin(const RelocationScene& scene, const LostView& view) = 0;
  // After the hypotheses followed a step that bumped.
  virtual void bumped(const RelocationScene& scene) = 0;
  // The next action, or nullopt to settle now.
  virtual std::optional<DoubtAction> next_action(const RelocationScene& scene, const LostView& view) = 0;

  double share_contradicted(const MapMatcher& matcher, const std::array<env::Object, 49>& objects, const ViewColours& colours,
                            const env::Pose& pose, int* compared) const;
  static MapMatcher matcher(const RelocationScene& scene, const RelocationConfig& config) {
    return MapMatcher(scene.map, scene.floor_colours, config.floor_colour);
  }

  const AgentConfig& config_;
  const RelocationConfig& relocation_;
  Hypotheses hypotheses_;

 private:
  void weigh_by_map(const RelocationScene& scene, const LostView& view);

  bool pending_ = false;
  int rechecks_left_ = 0;
};

}  // namespace haif::active
