#pragma once
// Places: one allocentric belief per room-sized region, each in its own frame (origin = the map
// pose where the place began). A view whose prediction error, before it is fused, exceeds the
// boundary threshold marks a transition; the hypotheses are the remembered places that claim the
// region the agent stands in and a new place, and the one that predicts the view best wins. A
// remembered place is also tested, without a surprise, when the agent walks into its region.
// After an unannounced move (relocation) the agent is lost: hypotheses are (place, pose) pairs
// matched against the view, followed through the agent's own motion and weighted by their summed
// prediction error until one is confident (REFERENCE.md §4.3, §6.5 with the §9 fixes).
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "haif/active/agent_config.hpp"
#include "haif/env/types.hpp"
#include "haif/models/place_model.hpp"

namespace haif::active {

struct PlaceRecord {
  models::Place belief;
  env::Pose origin;  // map frame
  int created_step = 0;
  int cells = 0;     // map cells first stood on inside this place
};

struct PlaceUpdate {
  int place = -1;
  double error = 0.0;  // prediction error of the view before fusing
  bool boundary = false;
  bool created = false;
  bool recognised = false;  // switched to a remembered place
};

struct Hypothesis {
  int place = -1;  // -1: a new place
  // In the place's frame; for a new place inside the known map (in_map), a map pose.
  env::Pose local;
  bool in_map = false;
  double summed_error = 0.0;
  double map_score = 0.0;  // the part of summed_error that came from add_evidence
  double probability = 0.0;
};

class Places {
 public:
  Places(models::PlaceModel& model, const AgentConfig& config) : model_(model), config_(config) {}

  // One step with a trusted map pose. `region_claimant` is the place that has stood on most cells
  // of the room-like region around the agent (free cells joined without crossing a door), or -1:
  // it proposes the remembered-place hypothesis, which the prediction error then accepts or not.
  // `came_through_door`: the last step left a door cell (a boundary when door_boundary is set).
  PlaceUpdate observe(const std::uint8_t* rgb, const env::Pose& map_pose, int step, int region_claimant, bool came_through_door);

  // --- relocation ---
  // Starts the hypotheses from the view seen right after the move. `candidate_cells` lists map
  // cells the agent may stand on (the free cells it knows).
  void begin_doubt(const std::uint8_t* rgb, const std::vector<env::Vec2>& candidate_cells);
  // The same from candidate map poses chosen elsewhere (the occupancy map's), each with the place
  // it belongs to or -1 for a cell of the map that no place owns; the hypotheses are then pruned
  // by their map evidence alone (relocation_margin), not by the place model's probability.
  void begin_doubt_at(const std::uint8_t* rgb, const std::vector<std::pair<int, env::Pose>>& candidates);
  // Follows every hypothesis through the executed action, then scores it on the new view.
  void follow(env::Action executed, bool collided, const std::uint8_t* rgb);
  bool lost() const { return lost_; }
  int doubt_steps() const { return doubt_steps_; }
  const std::vector<Hypothesis>& hypotheses() const { return hypotheses_; }
  // The winner once confident (or after max_doubt_steps); nullopt while in doubt. A memory
  // winner gives the map pose the agent stands at, and doubt ends.
  struct Resolution {
    int place = -1;  // -1: a new place won
    bool in_map = false;  // with place -1: the new place stands at map_pose of the old map; else the old map cannot be joined
    env::Pose map_pose;
  };
  std::optional<Resolution> try_resolve();
  // Ends the doubt now on the most probable hypothesis.
  Resolution settle();
  env::Pose hypothesis_map_pose(const Hypothesis& h) const { return h.in_map ? h.local : map_pose(h.place, h.local); }
  // Adds `extra_error(h)` to every hypothesis' summed error, then renormalises: evidence from
  // outside the place model (how well the occupancy map agrees with the view at h's pose).
  void add_evidence(const std::function<double(const Hypothesis&)>& extra_error);
  // Predicted views of the most probable memory hypotheses after `action`, for G_doubt.
  double doubt_free_energy(env::Action action);

  int current() const { return current_; }
  int size() const { return static_cast<int>(places_.size()); }
  const PlaceRecord& place(int i) const { return places_.at(static_cast<std::size_t>(i)); }
  PlaceRecord& place(int i) { return places_.at(static_cast<std::size_t>(i)); }
  env::Pose local(int place, const env::Pose& map_pose) const;
  env::Pose map_pose(int place, const env::Pose& local) const;
  int owner(int x, int y) const;  // the place a cell was first stood on in; -1 if none

 private:
  int create(const env::Pose& map_pose, int step);
  void claim(int place, const env::Pose& map_pose);
  void normalise();

  models::PlaceModel& model_;
  const AgentConfig& config_;
  std::vector<PlaceRecord> places_;
  std::map<std::pair<int, int>, int> owners_;
  int current_ = -1;

  bool lost_ = false;
  bool prune_by_map_ = false;
  int doubt_steps_ = 0;
  std::vector<Hypothesis> hypotheses_;
};

}  // namespace haif::active
