#include "haif/active/active_agent.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <set>

#include "allocentric_terms.hpp"
#include "candidates.hpp"
#include "free_energy.hpp"
#include "frontier.hpp"
#include "haif/active/tile_reader.hpp"
#include "haif/baselines/local_map.hpp"
#include "haif/cogmap/cognitive_map.hpp"
#include "haif/cogmap/map_render.hpp"
#include "haif/core/error.hpp"
#include "haif/core/rng.hpp"
#include "haif/env/view.hpp"
#include "haif/models/ego_imagination.hpp"
#include "haif/models/place_frame.hpp"
#include "haif/models/place_model.hpp"
#include "places.hpp"
#include "policies.hpp"
#include "predicted_floor.hpp"
#include "predicted_rooms.hpp"
#include "relocation/relocation.hpp"
#include "rooms.hpp"
#include "step_record.hpp"

namespace haif::active {
namespace {

using baselines::Occupancy;
using Decision = agent::StepOutput;  // its diagnostics are filled last, from the StepRecord

constexpr int kViewFloats = env::kViewPixels * env::kViewPixels * 3;

std::string policy_text(const Policy& p) {
  std::string s;
  for (env::Action a : p) s += a == env::Action::Forward ? 'F' : a == env::Action::TurnLeft ? 'L' : a == env::Action::TurnRight ? 'R' : '.';
  return s;
}

Decision act_by(env::Action action) {
  Decision d;
  d.action = action;
  return d;
}

Decision finish() {
  Decision d;
  d.finished = true;
  return d;
}

}  // namespace

struct ActiveAgent::State {
  // Everything built from the views since the memory began; a relocation that cannot join the
  // old map starts a new one.
  struct MapMemory {
    MapMemory(models::PlaceModel& model, const AgentConfig& config, const env::Odometry& at)
        : floor(config.visit_reach, static_cast<float>(config.room_floor_threshold)), places(model, config), cognitive_map(cogmap::CognitiveMapConfig{}), anchor_odometry{at.x, at.y, at.heading} {}

    baselines::LocalMap map;
    // Without decoded tiles: the floor the egocentric model predicts, and the cells stood on.
    PredictedFloor floor;
    // Without decoded tiles: the cell where the real view last showed a preferred tile.
    std::optional<env::Vec2> goal_cell;
    std::set<std::pair<int, int>> free_cells;  // cells the views showed as floor, door or goal
    // The floor colour each floor cell showed (the tile's centre pixel): the occupancy map alone
    // cannot tell a red room from a blue one.
    FloorColours floor_colours;
    Places places;
    cogmap::CognitiveMap cognitive_map;
    std::map<int, int> place_of_experience;
    // Goal routes over places (next_door_to): the doors stood on since the place last changed,
    // and how often each place was entered while routing.
    struct PlaceRouting {
      std::set<std::pair<int, int>> doors_passed;
      int place = -1;
      std::map<int, int> entries;
      bool looped = false;
      // A place entered a third time while routing is a loop (a goal's place voted wrong, a door
      // that leads back): the floor alone takes the agent to the goal from then on.
      void stand_in(int current) {
        if (current == place) return;
        doors_passed.clear();
        place = current;
        looped = looped || ++entries[current] > 2;
      }
    } place_routing;
    // Map frame = anchor_map composed with the odometry relative to anchor_odometry.
    env::Pose anchor_odometry;
    env::Pose anchor_map{0, 0, 0};
    bool on_door = false;  // the last trusted pose stood on a door cell
    bool relocated = false;  // an unannounced move happened since this memory began
  };

  // The rest of a chosen policy, executed without planning again unless something unexpected
  // happens, and the decision that chose it (recorded again on each of its steps).
  struct Commitment {
    Policy rest;
    int left = 0;
    std::string policy;
    CandidateKind kind = CandidateKind::Local;
    double free_energy = 0.0;
    double info_gain = 0.0;

    bool active() const { return !rest.empty() && left > 0; }
  };

  // What perception established this step.
  struct Perception {
    env::Pose pose;  // map frame
    PlaceUpdate place;
  };

  // The candidates of this step and the best W1 gain among the local ones.
  struct Evaluation {
    std::vector<Candidate> candidates;
    double best_local_gain = 0.0;
  };

  struct Choice {
    int index = -1;
    double probability = 0.0;
  };

  // --- what lives as long as the agent ---
  AgentConfig config;
  models::EgoImaginer ego;
  mutable models::PlaceModel allo;  // predictions change no belief; pictures ask for them from const code
  TileReader reader;
  GoalPreference preference;
  std::unique_ptr<Relocation> relocation;
  double prior_gain = 0.0;  // allocentric gain of a pose in a place never seen (the prior)

  // --- what an episode owns: reset_episode sets all of it ---
  agent::TaskInfo task;
  Rng rng{0};
  std::unique_ptr<MapMemory> memory;
  bool ego_fresh = true;  // the next digest follows a reset: its action led nowhere
  int lookahead = 4;
  int step = 0;
  Commitment commitment;
  Policy last_policy;  // the chosen policy and where it started, for pictures
  env::Pose last_pose;
  env::Pose decided_at;       // the cell of the last policy evaluation, and how many ran there
  int decisions_on_cell = 0;
  std::size_t goals_known = 0;

  State(const AgentConfig& c, const std::string& ego_path, const std::string& allo_path)
      : config(c),
        ego(ego_path, c.ego_samples, 0),
        allo(allo_path),
        reader(c.control_reads_tiles),
        preference(c.goal_colour_min, c.goal_colour_max),
        relocation(Relocation::make(config)) {
    const models::Place prior = allo.new_place();
    const models::PlaceEvaluation at_origin = allo.evaluate(prior, {env::Pose{0, 0, 0}});
    prior_gain = (config.allo_gain == "precision" ? at_origin.precision_gain : at_origin.info_gain).at(0);
  }

  void reset_episode(const agent::TaskInfo& t, const env::Odometry& at) {
    task = t;
    rng = Rng(t.seed);
    ego.reset();
    ego_fresh = true;
    reset_memory(at);
    relocation->reset();
    lookahead = config.lookahead;
    step = 0;
    commitment = Commitment{};
    last_policy.clear();
    last_pose = env::Pose{};
    decided_at = env::Pose{};
    decisions_on_cell = 0;
    goals_known = 0;
  }

  void reset_memory(const env::Odometry& at) { memory = std::make_unique<MapMemory>(allo, config, at); }

  env::Pose map_pose(const env::Odometry& o) const {
    const env::Pose relative = models::to_place_frame(memory->anchor_odometry, env::Pose{o.x, o.y, o.heading});
    return models::from_place_frame(memory->anchor_map, relative);
  }

  // The egocentric model (or the real bump) says a forward step is blocked now.
  bool forward_blocked(bool collided) const {
    const models::Imagination im = ego.imagine({{env::Action::Forward}}, false);
    return collided || im.collision(0, 0) > config.collision_threshold;
  }

  RelocationScene relocation_scene(bool collided) {
    MapMemory& m = *memory;
    const auto place_of = [&m](const env::Pose& p) {
      const int owner = m.places.owner(p.x, p.y);
      return owner >= 0 ? owner : region_claimant(m.map, m.places, p);
    };
    return RelocationScene{m.places, m.map, m.floor_colours, m.free_cells, place_of, [this, collided] { return forward_blocked(collided); }};
  }

  // ---------------------------------------------------------------- one step
  Decision decide(const env::Observation& observation, const std::array<env::Object, 49>& objects, StepRecord& record) {
    if (relocation->lost()) {
      if (std::optional<Decision> doubt = relocate(observation, objects, record)) return *doubt;
    }
    const Perception seen = perceive(observation, objects, record);
    if (std::optional<Decision> route = follow_known_goal(seen.pose, observation.collision, record)) return *route;
    if (std::optional<Decision> next = continue_commitment(observation, seen, record)) return *next;
    decisions_on_cell = seen.pose.x == decided_at.x && seen.pose.y == decided_at.y ? decisions_on_cell + 1 : 0;
    decided_at = seen.pose;
    Evaluation evaluation = evaluate_policies(observation, seen.pose);
    if (!evaluation.candidates.empty()) return select(evaluation, seen.pose, record);
    return when_stuck(observation, seen.pose, record);
  }

  // Lost: the relocation's next action, or nullopt once it settled (the step then goes on).
  std::optional<Decision> relocate(const env::Observation& observation, const std::array<env::Object, 49>& objects, StepRecord& record) {
    const LostView view{objects, observation.rgb.data(), observation.odometry, observation.action, observation.collision};
    const RelocationScene scene = relocation_scene(observation.collision);
    const DoubtStep step_taken = relocation->step(scene, view);
    if (const auto* settled = std::get_if<Settlement>(&step_taken)) {
      settle(*settled, observation.odometry, record);
      return std::nullopt;
    }
    const DoubtAction& doubt = std::get<DoubtAction>(step_taken);
    const nlohmann::json described = relocation->describe(scene, view);
    record.mechanism = "doubt";
    record.lost = true;
    record.hypotheses = described.at("hypotheses");
    record.place = described.at("place").get<int>();
    record.place_probabilities = described.at("place_probabilities");
    if (doubt.free_energy) {
      record.free_energy = doubt.free_energy;
    } else {
      Policy shown{doubt.action};
      shown.insert(shown.end(), doubt.plan.begin(), doubt.plan.end());
      record.policy = policy_text(shown);
      record.separation = doubt.separation;
    }
    return act_by(doubt.action);
  }

  void settle(const Settlement& settled, const env::Odometry& odometry, StepRecord& record) {
    if (settled.kind == HypothesisKind::NewMap) {
      reset_memory(odometry);
      record.relocalised = "new_map";
      return;
    }
    // Re-anchor odometry so that the agent stands where the winning hypothesis puts it.
    memory->anchor_odometry = env::Pose{odometry.x, odometry.y, odometry.heading};
    memory->anchor_map = settled.map_pose;
    memory->cognitive_map.set_lost(true);
    record.relocalised = memory->places.current();
  }

  // The view folded into the occupancy map, the places and the cognitive map, in the map frame.
  Perception perceive(const env::Observation& observation, const std::array<env::Object, 49>& objects, StepRecord& record) {
    MapMemory& m = *memory;
    const std::uint8_t* rgb = observation.rgb.data();
    const env::Pose pose = map_pose(observation.odometry);
    if (const std::optional<double> share = relocation->recheck(relocation_scene(observation.collision), objects, rgb, pose)) record.recheck = *share;
    integrate(objects, pose, rgb);
    // The relocation's candidate poses: where the views showed floor, or, without decoded tiles,
    // where the agent has stood.
    if (!config.control_reads_tiles) {
      m.free_cells.insert({pose.x, pose.y});
      m.floor.stand(pose);
      for (const env::Vec2& cell : preference.cells_in(rgb)) m.goal_cell = env::view_to_world(pose, cell.x, cell.y);
    }
    const bool came_through_door = m.on_door && m.map.at(pose.x, pose.y) != Occupancy::Door;
    m.on_door = m.map.at(pose.x, pose.y) == Occupancy::Door;
    if (config.place_boundary == "predicted_room") probe_neighbours(pose);
    const PlaceUpdate place = place_update(rgb, pose, came_through_door);
    feed_cognitive_map(pose, place.place);
    if (!m.map.goals().empty() || m.goal_cell) m.cognitive_map.remember_observation("goal");
    record.believed = pose;
    record.place = place.place;
    record.place_probabilities = {{std::to_string(place.place), 1.0}};
    record.place_error = place.error;
    if (place.created) record.place_event = "new";
    if (place.recognised) record.place_event = "recognised";
    record.experience = m.cognitive_map.current();
    return {pose, place};
  }

  // The cells beside, ahead and diagonally ahead of the agent, asked of the egocentric model
  // before the room cue reads them: the cue's 2x2 blocks need them now, and a route followed to
  // its end (a goal route, a committed exploration route) imagines nothing on the way.
  void probe_neighbours(const env::Pose& pose) {
    using env::Action;
    static const std::vector<Policy> kProbes{{Action::Forward},
                                             {Action::TurnLeft, Action::Forward},
                                             {Action::TurnRight, Action::Forward},
                                             {Action::Forward, Action::TurnLeft, Action::Forward},
                                             {Action::Forward, Action::TurnRight, Action::Forward}};
    memory->floor.note_probes(pose, kProbes, ego.imagine(kProbes, false), static_cast<float>(config.collision_threshold));
  }

  PlaceUpdate place_update(const std::uint8_t* rgb, const env::Pose& pose, bool came_through_door) {
    MapMemory& m = *memory;
    if (config.place_boundary == "prediction") return m.places.observe(rgb, pose, step, region_claimant(m.map, m.places, pose), came_through_door);
    if (config.place_boundary == "predicted_room") {
      const RoomCue room = predicted_room_cue(m.floor, m.places, pose, config.room_extent);
      const int current = m.places.current();
      return m.places.observe_room(rgb, pose, step, room.in_room, room.owner, current >= 0 && place_has_predicted_room(m.floor, m.places, current));
    }
    // Without place shifting every step stands outside any room: the first place stays.
    const RoomCue room = config.place_boundary == "none" ? RoomCue{} : room_cue(m.map, m.floor_colours, m.places, pose);
    return m.places.observe_room(rgb, pose, step, room.in_room, room.owner);
  }

  void integrate(const std::array<env::Object, 49>& objects, const env::Pose& pose, const std::uint8_t* rgb) {
    MapMemory& m = *memory;
    m.map.integrate(objects, pose);
    for (int i = 0; i < env::kViewTiles; ++i) {
      for (int j = 0; j < env::kViewTiles; ++j) {
        const env::Object o = objects[static_cast<std::size_t>(i * env::kViewTiles + j)];
        if (o != env::Object::Floor && o != env::Object::Door && o != env::Object::Goal) continue;
        const env::Vec2 w = env::view_to_world(pose, i, j);
        m.free_cells.insert({w.x, w.y});
        // The agent's own cell reads as Empty, so its arrow is never taken for a floor colour.
        if (o == env::Object::Floor) m.floor_colours[{w.x, w.y}] = tile_colour(rgb, i, j);
      }
    }
  }

  void feed_cognitive_map(const env::Pose& pose, int place) {
    MapMemory& m = *memory;
    // One-hot identities keep places apart in the view cells; a shared one would merge two.
    if (place >= config.max_places) {
      throw Error("haif agent: more places than max_places (" + std::to_string(config.max_places) + "): raise agent.max_places");
    }
    cogmap::PlaceObservation observation;
    observation.descriptor.assign(static_cast<std::size_t>(config.max_places), 0.0f);
    observation.descriptor[static_cast<std::size_t>(place)] = 1.0f;
    const env::Pose local = m.places.local(place, pose);
    observation.local_pose = cogmap::Pose2{static_cast<double>(local.x), static_cast<double>(local.y), cogmap::wrap_angle(local.dir * cogmap::kPi / 2)};
    const cogmap::Pose2 odometry{static_cast<double>(pose.x), static_cast<double>(pose.y), cogmap::wrap_angle(pose.dir * cogmap::kPi / 2)};
    const cogmap::StepResult r = m.cognitive_map.on_step(odometry, observation);
    if (r.experience >= 0) m.place_of_experience.emplace(r.experience, place);
  }

  // A goal seen on a goal task: the shortest known route to it.
  std::optional<Decision> follow_known_goal(const env::Pose& pose, bool collided, StepRecord& record) const {
    const baselines::LocalMap& map = memory->map;
    const std::optional<env::Vec2>& seen = memory->goal_cell;
    if (task.task != agent::Task::ReachGoal || (map.goals().empty() && !seen)) return std::nullopt;
    std::vector<int> place_route;
    const std::optional<env::Vec2> door = config.goal_route == "places" && seen ? next_door_to(*seen, pose, place_route) : std::nullopt;
    const env::Vec2 target = door ? *door : seen ? *seen : env::Vec2{};
    const auto path = config.control_reads_tiles ? map.plan(pose, [&map](const env::Pose& p) { return map.at(p.x, p.y) == Occupancy::Goal; })
                                                 : memory->floor.route_to(pose, target.x, target.y);
    if (!path) return std::nullopt;
    if (!config.control_reads_tiles && collided && !path->empty() && path->front() == env::Action::Forward) {
      // A wall where the remembered floor leads. After an unannounced move the pose is likely
      // not what the map believes (the relocation settled wrong): doubt again, and trust the
      // goal's memory no more (its frame was the wrong one; the next sight of it sets it anew).
      // Otherwise the floor was mispredicted: the bump corrects it and the route is planned again.
      if (memory->relocated) {
        memory->goal_cell.reset();
        relocation->moved();
        return act_by(env::Action::TurnLeft);
      }
      memory->floor.bumped(pose);
      return follow_known_goal(pose, false, record);
    }
    if (path->empty() && !config.control_reads_tiles) {
      // Standing where the goal was seen, and the episode goes on: the memory was wrong (a wrong
      // relocation moved it). The real view's preference is trusted again from here.
      memory->goal_cell.reset();
      return std::nullopt;
    }
    if (path->empty()) {
      record.mechanism = "goal_reached";
      return finish();
    }
    record.mechanism = door ? "place_route" : "goal_route";
    record.policy = policy_text(*path);
    if (config.goal_route != "places") {
      const std::vector<int> goal_places = memory->cognitive_map.places_with_observation("goal");
      if (!goal_places.empty()) place_route = memory->cognitive_map.route_to(goal_places.front()).places;
    }
    record.place_route = place_route;
    return act_by(path->front());
  }

  // The goal's place is the one whose room holds its cell (the room cue's vote of the cells
  // stood on around it, as for the agent's own cell). From another place, Dijkstra over the
  // cognitive map's places gives the next place, and the door by which it was entered (its first
  // cell, in its own frame) is the sub-objective: the next cell to route to over the floor.
  // nullopt (route straight to the goal): the goal is in this place or in no place yet, the map
  // knows no way or no door left. A door stood on is passed: its place's cue may not switch there
  // (a door remembered one cell short of the room), and routing back to it would loop.
  std::optional<env::Vec2> next_door_to(const env::Vec2& goal, const env::Pose& pose, std::vector<int>& place_route) const {
    MapMemory& m = *memory;
    MapMemory::PlaceRouting& routing = m.place_routing;
    routing.stand_in(m.places.current());
    if (routing.looped) return std::nullopt;
    const int goal_place = predicted_room_cue(m.floor, m.places, env::Pose{goal.x, goal.y, 0}, config.room_extent).owner;
    if (goal_place < 0 || goal_place == m.places.current() || relocation->lost()) return std::nullopt;
    std::optional<int> goal_experience;
    for (const auto& [experience, place] : m.place_of_experience) {
      if (place == goal_place) goal_experience = experience;
    }
    if (!goal_experience) return std::nullopt;
    const cogmap::Route route = m.cognitive_map.route_to(*goal_experience);
    for (const int experience : route.places) place_route.push_back(m.place_of_experience.count(experience) ? m.place_of_experience.at(experience) : -1);
    for (const cogmap::RouteStep& hop : route.steps) {
      const auto next = m.place_of_experience.find(hop.next);
      if (next == m.place_of_experience.end()) return std::nullopt;
      if (next->second == m.places.current()) continue;  // another experience of this same place
      if (!hop.entry_door) return std::nullopt;
      const env::Pose local{static_cast<int>(std::lround(hop.entry_door->x)), static_cast<int>(std::lround(hop.entry_door->y)), 0};
      const env::Pose door = m.places.map_pose(next->second, local);
      if (door.x == pose.x && door.y == pose.y) routing.doors_passed.insert({door.x, door.y});
      if (routing.doors_passed.count({door.x, door.y})) continue;
      return env::Vec2{door.x, door.y};
    }
    return std::nullopt;
  }

  // The chosen policy goes on unless something it did not expect happened.
  std::optional<Decision> continue_commitment(const env::Observation& observation, const Perception& seen, StepRecord& record) {
    const baselines::LocalMap& map = memory->map;
    const bool new_goal = map.goals().size() != goals_known;
    goals_known = map.goals().size();
    // A place the prediction error switched to is a surprise; a room the map saw coming is not.
    const bool place_surprise = config.place_boundary == "prediction" && (seen.place.created || seen.place.recognised);
    const bool surprised = observation.collision || place_surprise || new_goal;
    if (commitment.active() && !surprised) {
      const env::Action next = commitment.rest.front();
      const env::Pose ahead = advance(seen.pose, env::Action::Forward);
      const bool wall_ahead = next == env::Action::Forward && (config.control_reads_tiles ? !map.passable(ahead.x, ahead.y) && map.at(ahead.x, ahead.y) != Occupancy::Unknown
                                                                                      : !memory->floor.floor(ahead.x, ahead.y));
      if (!wall_ahead) {
        commitment.rest.erase(commitment.rest.begin());
        --commitment.left;
        record.mechanism = "efe";
        record.policy = commitment.policy;
        record.policy_kind = kind_name(commitment.kind);
        record.free_energy = commitment.free_energy;
        record.info_gain = commitment.info_gain;
        record.continued = true;
        return act_by(next);
      }
    }
    commitment = Commitment{};
    last_policy.clear();
    return std::nullopt;
  }

  // ---------------------------------------------------------------- the policies
  std::vector<Candidate> local(const env::Pose& pose, int lookahead_now, bool collided) const {
    PredictedFloor* floor = config.control_reads_tiles ? nullptr : &memory->floor;
    const LocalPolicyScene scene{memory->map, ego, config, preference, task.task == agent::Task::ReachGoal, floor};
    return local_candidates(scene, pose, lookahead_now, collided);
  }

  void score(std::vector<Candidate>& candidates, const env::Pose& pose) const {
    const bool seek_goal = task.task == agent::Task::ReachGoal && config.w_allo_preference > 0.0;
    const AllocentricScene scene{memory->map, memory->places, prior_gain, config.w_allo_model_gain > 0.0, seek_goal ? &preference : nullptr,
                                 config.control_reads_tiles, config.allo_gain == "precision",
                                 config.control_reads_tiles ? nullptr : &memory->floor};
    score_allocentric(candidates, pose, scene);
  }

  // Local policies, then the routes to what is left when nothing local is worth seeing: they
  // replace the local policies, whose only pull would be the egocentric gain (beside them, agents
  // wandered on it to the budget: docs/RESULTS.md, "Why the defaults").
  Evaluation evaluate_policies(const env::Observation& observation, const env::Pose& pose) const {
    Evaluation e;
    e.candidates = local(pose, lookahead, observation.collision);
    score(e.candidates, pose);
    for (const Candidate& c : e.candidates) e.best_local_gain = std::max(e.best_local_gain, w1_gain(c.terms));
    if (turning_on_one_cell()) e.best_local_gain = 0.0;
    if (e.best_local_gain < config.routes_below_gain) {
      std::vector<Candidate> routes = config.control_reads_tiles ? route_candidates(memory->map, pose, config.route_candidates)
                                                                 : route_candidates(memory->floor, pose, config.route_candidates);
      if (!routes.empty()) {
        score(routes, pose);
        e.candidates = std::move(routes);
      }
    }
    return e;
  }

  bool turning_on_one_cell() const { return config.plateau_after_turns > 0 && decisions_on_cell >= config.plateau_after_turns; }

  // The gain W1 plans by: the map's, or the place model's when the map's weighs nothing.
  double w1_gain(const PolicyTerms& t) const { return config.w_map_gain > 0.0 ? t.map_gain : t.allo_model_gain; }

  // G of every candidate, and one drawn from softmax(-gamma G).
  Choice choose(std::vector<Candidate>& candidates) {
    std::vector<double> g;
    for (Candidate& c : candidates) g.push_back(c.free_energy = expected_free_energy(c.terms, config));
    const std::vector<double> p = policy_probabilities(g, config.gamma);
    const int chosen = choose_policy(p, config.sample_policy, rng);
    return {chosen, p[static_cast<std::size_t>(chosen)]};
  }

  // Exploration is over when no known pose's view would show an unknown cell and the step has
  // nothing better to do: no candidate at all, or a local one while nothing local is worth it.
  bool exploration_finished(const env::Pose& pose, const Candidate* chosen, double best_local_gain) const {
    if (task.task != agent::Task::Explore) return false;
    if (chosen != nullptr && !(chosen->kind == CandidateKind::Local && best_local_gain < config.routes_below_gain)) return false;
    return config.control_reads_tiles ? !frontier_left(memory->map, pose) : !memory->floor.unvisited_reachable(pose);
  }

  Decision select(Evaluation& evaluation, const env::Pose& pose, StepRecord& record) {
    const Choice choice = choose(evaluation.candidates);
    const Candidate& c = evaluation.candidates[static_cast<std::size_t>(choice.index)];
    if (exploration_finished(pose, &c, evaluation.best_local_gain)) {
      record.mechanism = "finished";
      return finish();
    }
    last_policy = c.actions;
    last_pose = pose;
    lookahead = config.lookahead;
    record.mechanism = "efe";
    record.policy = policy_text(c.actions);
    record.policy_kind = kind_name(c.kind);
    record.free_energy = c.free_energy;
    record.probability = choice.probability;
    record.info_gain = c.terms.map_gain;
    record.model_gain = c.terms.allo_model_gain;
    record.ego_gain = c.terms.ego_gain;
    record.preference = c.terms.allo_preference + c.terms.ego_preference;
    record.policies = evaluation.candidates.size();
    const bool whole = config.commit_routes && c.kind == CandidateKind::Route;
    const int commit = whole ? static_cast<int>(c.actions.size()) : config.commit_steps;
    commitment = Commitment{Policy(c.actions.begin() + 1, c.actions.end()), commit - 1, *record.policy, c.kind, c.free_energy, c.terms.map_gain};
    return act_by(c.actions.front());
  }

  // ---------------------------------------------------------------- no policy: the fallbacks
  Decision when_stuck(const env::Observation& observation, const env::Pose& pose, StepRecord& record) {
    if (exploration_finished(pose, nullptr, 0.0)) {
      record.mechanism = "finished";
      return finish();
    }
    for (const std::string& fallback : config.fallbacks) {
      std::optional<Decision> d;
      if (fallback == "grow_lookahead") d = grow_lookahead(observation, pose, record);
      if (fallback == "least_recent_place") d = least_recent_place(pose, record);
      if (fallback == "ego_push") d = ego_push(observation.collision, record);
      if (d) return *d;
    }
    record.mechanism = "turn";
    return act_by(env::Action::TurnLeft);
  }

  std::optional<Decision> grow_lookahead(const env::Observation& observation, const env::Pose& pose, StepRecord& record) {
    while (lookahead < config.max_lookahead) {
      ++lookahead;
      std::vector<Candidate> wider = local(pose, lookahead, observation.collision);
      if (wider.empty()) continue;
      score(wider, pose);
      const Candidate& c = wider[static_cast<std::size_t>(choose(wider).index)];
      record.mechanism = "grow_lookahead";
      record.lookahead = lookahead;
      record.policy = policy_text(c.actions);
      record.info_gain = c.terms.map_gain;
      return act_by(c.actions.front());
    }
    return std::nullopt;
  }

  // Towards the origin of the place the cognitive map visited least recently.
  std::optional<Decision> least_recent_place(const env::Pose& pose, StepRecord& record) const {
    const MapMemory& m = *memory;
    const auto it = m.place_of_experience.find(m.cognitive_map.least_recently_visited_neighbour());
    if (it == m.place_of_experience.end()) return std::nullopt;
    const env::Pose target = m.places.place(it->second).origin;
    const auto path = m.map.plan(pose, [&](const env::Pose& p) { return p.x == target.x && p.y == target.y; });
    if (!path || path->empty()) return std::nullopt;
    record.mechanism = "least_recent_place";
    record.policy = policy_text(*path);
    return act_by(path->front());
  }

  // The single action the egocentric model is surest does not collide, forward first.
  Decision ego_push(bool collided, StepRecord& record) {
    const bool blocked = forward_blocked(collided);
    record.mechanism = "ego_push";
    return act_by(blocked ? (rng.bernoulli(0.5) ? env::Action::TurnLeft : env::Action::TurnRight) : env::Action::Forward);
  }
};

ActiveAgent::ActiveAgent(const AgentConfig& config, const std::string& ego_checkpoint, const std::string& allo_checkpoint)
    : s_(std::make_unique<State>(config, ego_checkpoint, allo_checkpoint)) {}

ActiveAgent::~ActiveAgent() = default;

void ActiveAgent::begin_episode(const agent::TaskInfo& task, const env::Observation& first) { s_->reset_episode(task, first.odometry); }

void ActiveAgent::change_task(const agent::TaskInfo& task, const env::Observation& current) {
  State& s = *s_;
  s.task = task;
  if (!task.returned_to_start && !task.relocated) return;
  // The move broke the egocentric model's short-term context, and whatever was planned from the
  // old pose.
  s.ego.reset();
  s.ego_fresh = true;
  s.commitment = State::Commitment{};
  s.memory->on_door = false;  // the last cell is not where we came from
  if (task.returned_to_start) {
    s.memory->anchor_odometry = env::Pose{current.odometry.x, current.odometry.y, current.odometry.heading};
    s.memory->anchor_map = env::Pose{0, 0, 0};
  }
  if (task.relocated) {
    s.relocation->moved();
    s.memory->relocated = true;
  }
}

agent::StepOutput ActiveAgent::act(const env::Observation& observation) {
  State& s = *s_;
  ++s.step;
  const std::uint8_t* rgb = observation.rgb.data();
  s.ego.digest(s.ego_fresh ? env::Action::NoOp : observation.action, rgb);
  s.ego_fresh = false;
  // Without decoded tiles (preset paper) every cell is unseen: the occupancy map stays empty and
  // only the models, the places and the cognitive map decide.
  const std::array<env::Object, 49> objects = s.config.control_reads_tiles ? s.reader.read(rgb) : std::array<env::Object, 49>{};
  StepRecord record;
  agent::StepOutput out = s.decide(observation, objects, record);
  out.diagnostics = record.to_json();
  return out;
}

std::vector<ImageRGB> ActiveAgent::imagined_views(int count) const {
  const State& s = *s_;
  const Places& places = s.memory->places;
  std::vector<ImageRGB> out;
  if (s.last_policy.empty() || places.current() < 0 || s.relocation->lost()) return out;
  std::vector<env::Pose> poses;
  for (const env::Pose& p : policy_poses(s.last_pose, s.last_policy)) {
    if (static_cast<int>(poses.size()) == count) break;
    poses.push_back(places.local(places.current(), p));
  }
  const std::vector<float> views = s.allo.predict(places.place(places.current()).belief, poses);
  for (std::size_t k = 0; k < poses.size(); ++k) {
    ImageRGB image(env::kViewPixels, env::kViewPixels);
    for (std::size_t i = 0; i < image.pixels.size(); ++i) {
      const float v = views[k * kViewFloats + i];
      image.pixels[i] = static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
    }
    out.push_back(std::move(image));
  }
  return out;
}

ImageRGB ActiveAgent::cognitive_map_picture(int pixels_per_cell) const {
  cogmap::MapRenderStyle style;
  style.pixels_per_cell = pixels_per_cell;
  return cogmap::render_cognitive_map(s_->memory->cognitive_map, style);
}

void ActiveAgent::draw_map_over(ImageRGB& maze, const env::Pose& true_pose, int tile_size) const {
  const cogmap::CognitiveMap& map = s_->memory->cognitive_map;
  const cogmap::Pose2 truth{static_cast<double>(true_pose.x), static_cast<double>(true_pose.y), cogmap::wrap_angle(true_pose.dir * cogmap::kPi / 2)};
  cogmap::MapRenderStyle style;
  style.pixels_per_cell = tile_size;
  cogmap::draw_cognitive_map_over(maze, map, cogmap::compose(truth, cogmap::inverse(map.global_pose())), tile_size, style);
}

}  // namespace haif::active
