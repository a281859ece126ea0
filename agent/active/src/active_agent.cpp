#include "haif/active/active_agent.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "candidates.hpp"
#include "commitment.hpp"
#include "fallbacks.hpp"
#include "goal_follower.hpp"
#include "free_energy.hpp"
#include "haif/active/haif_agent.hpp"
#include "haif/active/tile_reader.hpp"
#include "haif/cogmap/map_render.hpp"
#include "haif/core/rng.hpp"
#include "haif/models/ego_imagination.hpp"
#include "haif/models/place_model.hpp"
#include "haif/models/view_reader.hpp"
#include "map_memory.hpp"
#include "policies.hpp"
#include "policy_planner.hpp"
#include "relocation/map_matcher.hpp"
#include "relocation/relocation.hpp"
#include "step_output.hpp"
#include "step_record.hpp"
#include "world/world.hpp"

namespace haif::active {

using agent::StepOutput;

struct ActiveAgent::State {
  // What perception established this step.
  struct Perception {
    env::Pose pose;  // map frame
    PlaceUpdate place;
  };

  // --- what lives as long as the agent ---
  AgentConfig config;
  models::EgoImaginer ego;
  mutable models::PlaceModel allo;  // predictions change no belief; pictures ask for them from const code
  std::unique_ptr<models::ViewReader> view_reader;  // cell_reader "learned" only
  // Whether a tile may be decoded during this agent's calls: only the exact reader of the world of
  // tiles decodes; under the paper preset and the learned reader every TileReader refuses.
  bool decodes_tiles;
  GoalPreference preference;
  std::unique_ptr<Relocation> relocation;
  Fallbacks fallbacks;
  PlaceBoundary boundary;  // "room_floor" and "predicted_room" both read the world's room cue (validate pairs each with its world)
  GoalFollower goal_follower;
  PolicyPlanner planner;

  // --- what an episode owns: reset_episode sets all of it ---
  agent::TaskInfo task;
  Rng rng{0};
  std::unique_ptr<MapMemory> memory;
  bool ego_fresh = true;  // the next digest follows a reset: its action led nowhere
  int lookahead = 4;
  Commitment commitment;
  Policy last_policy;  // the chosen policy and where it started, for pictures
  bool followed_goal = false;  // the last action was the goal follower's
  env::Pose last_pose;
  env::Pose decided_at;  // the cell of the last policy evaluation, and how many ran there
  int decisions_on_cell = 0;
  std::size_t goals_known = 0;
  std::optional<env::Pose> believed_before;  // the last step's map pose, for the pose tracker
  bool tracks_pose = false;  // track_pose, where the world keeps an occupancy map to match views against

  State(const AgentConfig& c, const std::string& ego_path, const std::string& allo_path, const std::string& view_path)
      : config(c),
        ego(ego_path, c.ego_samples, 0),
        allo(allo_path),
        view_reader(c.cell_reader == CellReader::Learned ? std::make_unique<models::ViewReader>(view_path) : nullptr),
        decodes_tiles(c.control_reads_tiles && c.cell_reader == CellReader::Tiles),
        preference(c.goal_colour_min, c.goal_colour_max),
        relocation(Relocation::make(config)),
        fallbacks(c.fallbacks),
        boundary(c.place_boundary),
        goal_follower(c.goal_route == GoalRoute::Places),
        planner(config, ego, preference, prior_gain(allo, c)) {}

  // The place model's gain at a pose of a place never seen (the prior), as W1' weighs it.
  static double prior_gain(models::PlaceModel& model, const AgentConfig& c) {
    const models::PlaceEvaluation at_origin = model.evaluate(model.new_place(), {env::Pose{0, 0, 0}});
    return (c.allo_gain == AlloGain::Precision ? at_origin.precision_gain : at_origin.info_gain).at(0);
  }

  void reset_episode(const agent::TaskInfo& t, const env::Odometry& at) {
    task = t;
    rng = Rng(t.seed);
    ego.reset();
    ego_fresh = true;
    reset_memory(at);
    relocation->reset();
    lookahead = config.lookahead;
    commitment.clear();
    last_policy.clear();
    last_pose = env::Pose{};
    decided_at = env::Pose{};
    decisions_on_cell = 0;
    goals_known = 0;
    believed_before.reset();
  }

  void reset_memory(const env::Odometry& at) {
    memory = std::make_unique<MapMemory>(allo, config, make_world(config, ego, preference, view_reader.get()), at);
    tracks_pose = config.track_pose && memory->world->keeps_occupancy_map();
  }

  World& world() const { return *memory->world; }

  // The egocentric model (or the real bump) says a forward step is blocked now.
  bool forward_blocked(bool collided) const {
    const models::Imagination im = ego.imagine({{env::Action::Forward}}, false);
    return collided || im.collision(0, 0) > config.collision_threshold;
  }

  RelocationScene relocation_scene(bool collided) {
    MapMemory& m = *memory;
    const auto place_of = [&m](const env::Pose& p) {
      const int owner = m.places.owner(p.x, p.y);
      return owner >= 0 ? owner : m.world->region_claimant(m.places, p);
    };
    return RelocationScene{m.places, m.world->occupancy(), m.world->floor_colours(), m.world->free_cells(), place_of,
                           [this, collided] { return forward_blocked(collided); }};
  }

  // ---------------------------------------------------------------- one step
  StepOutput decide(const env::Observation& observation, StepRecord& record) {
    const ViewCells cells = world().read(observation.rgb.data());
    if (relocation->lost()) {
      if (std::optional<StepOutput> doubt = relocate(observation, cells, record)) return *doubt;
    }
    const Perception seen = perceive(observation, cells, record);
    const bool bumped_on_goal_route = observation.collision && followed_goal;
    followed_goal = false;
    if (seeking_goal()) {
      if (std::optional<StepOutput> route = goal_follower.follow(*memory, *relocation, seen.pose, bumped_on_goal_route, record)) {
        followed_goal = true;
        return *route;
      }
    }
    if (std::optional<StepOutput> next = continue_commitment(observation, seen, record)) return *next;
    decisions_on_cell = seen.pose.x == decided_at.x && seen.pose.y == decided_at.y ? decisions_on_cell + 1 : 0;
    decided_at = seen.pose;
    PolicyPlanner::Evaluation evaluation =
        planner.evaluate(world(), memory->places, seen.pose, lookahead, observation.collision, seeking_goal(), turning_on_one_cell());
    if (!evaluation.candidates.empty()) return select(evaluation, seen.pose, record);
    return when_stuck(observation, seen.pose, record);
  }

  // Lost: the relocation's next action, or nullopt once it settled (the step then goes on).
  std::optional<StepOutput> relocate(const env::Observation& observation, const ViewCells& cells, StepRecord& record) {
    const ViewColours colours = world().colours(observation.rgb.data());
    const LostView view{cells, colours, observation.rgb.data(), observation.odometry, observation.action, observation.collision};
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
      // Built by reserve and push_back: GCC 12 warns (-Warray-bounds, falsely) on inserting a range
      // after a one-element initialiser once the unity build inlines it here.
      Policy shown;
      shown.reserve(doubt.plan.size() + 1);
      shown.push_back(doubt.action);
      for (const env::Action a : doubt.plan) shown.push_back(a);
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
    memory->anchor(odometry, settled.map_pose);
    memory->cognitive_map.set_lost(true);
    record.relocalised = memory->places.current();
  }

  // Odometry that misreported this step (a slipped step or turn, a heading that drifted by a
  // quarter turn) shows as a view the map contradicts at the reported pose. Where the pose the
  // commanded action would have reached from the last believed pose, or the reported cell facing
  // a quarter turn off, explains the view (almost) without contradiction, the map is re-anchored
  // there: the agent's pose comes from its map, not from odometry alone. With exact odometry and
  // exact views in a static maze the reported pose never contradicts the map, so nothing changes.
  void track_pose(const env::Observation& observation, const ViewCells& cells, StepRecord& record) {
    constexpr int kContradictedCells = 3;  // at the reported pose, before a correction is sought
    constexpr int kCandidateContradicted = 1;  // at most, at the pose taken instead
    constexpr int kCandidateCompared = 8;      // at least: a view of cells the map never held proves nothing
    MapMemory& m = *memory;
    if (!tracks_pose || !believed_before) return;
    // Cells only: the matcher does not compare colours here.
    const MapMatcher matcher(world().occupancy(), world().floor_colours(), false);
    const ViewColours no_colours{};
    const env::Pose reported = m.map_pose(observation.odometry);
    const MapAgreement at_reported = matcher.compare(cells, no_colours, reported);
    if (at_reported.contradicted < kContradictedCells) return;
    const env::Pose moved = observation.collision ? *believed_before : advance(*believed_before, observation.action);
    std::optional<env::Pose> best;
    int best_contradicted = at_reported.contradicted - kContradictedCells + 1;
    for (const env::Pose& base : {reported, moved}) {
      for (const int turn : {0, 1, 3}) {
        const env::Pose candidate{base.x, base.y, (base.dir + turn) & 3};
        if (candidate == reported) continue;
        const MapAgreement a = matcher.compare(cells, no_colours, candidate);
        if (a.compared >= kCandidateCompared && a.contradicted <= kCandidateContradicted && a.contradicted < best_contradicted) {
          best = candidate;
          best_contradicted = a.contradicted;
        }
      }
    }
    if (!best) return;
    m.anchor(observation.odometry, *best);
    record.pose_corrected = true;
  }

  // The view folded into the world, the places and the cognitive map, in the map frame.
  Perception perceive(const env::Observation& observation, const ViewCells& cells, StepRecord& record) {
    MapMemory& m = *memory;
    const std::uint8_t* rgb = observation.rgb.data();
    track_pose(observation, cells, record);
    const env::Pose pose = m.map_pose(observation.odometry);
    believed_before = pose;
    if (const std::optional<double> share = relocation->recheck(relocation_scene(observation.collision), cells, world().colours(rgb), pose)) {
      record.recheck = *share;
    }
    m.world->observe(cells, rgb, pose);
    // A bump is sensed: whatever the floor said, the cell ahead is none (a route over the
    // predicted floor would walk into it again on every step).
    if (observation.collision) {
      goal_follower.sensed_bump(m, pose, record);
      m.world->bumped(pose);
    }
    const bool came_through_door = m.on_door && !m.world->door(pose.x, pose.y);
    m.on_door = m.world->door(pose.x, pose.y);
    const PlaceUpdate place = place_update(rgb, pose, came_through_door);
    m.feed_cognitive_map(pose, place.place, config.max_places);
    if (m.world->goal()) m.cognitive_map.remember_observation("goal");
    record.believed = pose;
    record.place = place.place;
    record.place_probabilities = {{std::to_string(place.place), 1.0}};
    record.place_error = place.error;
    if (place.created) record.place_event = "new";
    if (place.recognised) record.place_event = "recognised";
    record.experience = m.cognitive_map.current();
    return {pose, place};
  }

  PlaceUpdate place_update(const std::uint8_t* rgb, const env::Pose& pose, bool came_through_door) {
    MapMemory& m = *memory;
    switch (boundary) {
      case PlaceBoundary::Prediction:
        return m.places.observe(rgb, pose, m.world->region_claimant(m.places, pose), came_through_door);
      case PlaceBoundary::None:  // every step stands outside any room: the first place stays
        return m.places.observe_room(rgb, pose, false, -1);
      case PlaceBoundary::RoomFloor:
      case PlaceBoundary::PredictedRoom:
        break;
    }
    const RoomCue room = m.world->room(m.places, pose);
    return m.places.observe_room(rgb, pose, room.in_room, room.owner, m.world->place_has_room(m.places, m.places.current()));
  }

  // The chosen policy goes on unless something it did not expect happened.
  std::optional<StepOutput> continue_commitment(const env::Observation& observation, const Perception& seen, StepRecord& record) {
    const std::size_t goals = world().goal_cells_decoded();
    const bool new_goal = goals != goals_known;
    goals_known = goals;
    // A place the prediction error switched to is a surprise; a room the map saw coming is not.
    const bool place_surprise = boundary == PlaceBoundary::Prediction && (seen.place.created || seen.place.recognised);
    const bool surprised = observation.collision || place_surprise || new_goal;
    const World& w = world();
    const std::optional<env::Action> next = commitment.next(seen.pose, surprised, [&w](int x, int y) { return w.enterable(x, y); });
    if (!next) {
      last_policy.clear();
      return std::nullopt;
    }
    const CommittedDecision& d = commitment.decision();
    record.mechanism = "efe";
    record.policy = d.policy;
    record.policy_kind = kind_name(d.kind);
    record.free_energy = d.free_energy;
    record.info_gain = d.info_gain;
    record.map_gain = d.map_gain;
    record.continued = true;
    return act_by(*next);
  }

  // ---------------------------------------------------------------- the policies
  bool seeking_goal() const { return task.task == agent::Task::ReachGoal; }
  bool turning_on_one_cell() const { return config.plateau_after_turns > 0 && decisions_on_cell >= config.plateau_after_turns; }

  // Exploration is over when nothing known is left to reveal and the step has nothing better to
  // do: no candidate at all, or a local one while nothing local is worth it.
  bool exploration_finished(const env::Pose& pose, const Candidate* chosen, double best_local_gain) const {
    if (task.task != agent::Task::Explore) return false;
    if (chosen != nullptr && !(chosen->kind == CandidateKind::Local && best_local_gain < config.routes_below_gain)) return false;
    return !world().exploration_left(pose);
  }

  StepOutput select(PolicyPlanner::Evaluation& evaluation, const env::Pose& pose, StepRecord& record) {
    const PolicyPlanner::Choice choice = planner.choose(evaluation.candidates, rng);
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
    record.info_gain = planner.w1_gain(c.terms);
    if (world().keeps_occupancy_map()) record.map_gain = c.terms.map_gain;
    record.model_gain = c.terms.allo_model_gain;
    record.ego_gain = c.terms.ego_gain;
    record.preference = c.terms.allo_preference + c.terms.ego_preference;
    record.policies = evaluation.candidates.size();
    const bool whole = config.commit_routes && c.kind == CandidateKind::Route;
    commitment.begin(c, whole ? static_cast<int>(c.actions.size()) : config.commit_steps,
                     CommittedDecision{*record.policy, c.kind, c.free_energy, *record.info_gain, record.map_gain});
    return act_by(c.actions.front());
  }

  // ---------------------------------------------------------------- no policy: the fallbacks
  StepOutput when_stuck(const env::Observation& observation, const env::Pose& pose, StepRecord& record) {
    if (exploration_finished(pose, nullptr, 0.0)) {
      record.mechanism = "finished";
      return finish();
    }
    const std::optional<StepOutput> d = fallbacks.first<StepOutput>([&](Fallback f) -> std::optional<StepOutput> {
      switch (f) {
        case Fallback::GrowLookahead: return grow_lookahead(observation, pose, record);
        case Fallback::LeastRecentPlace: return least_recent_place(pose, record);
        case Fallback::EgoPush: return ego_push(observation.collision, record);
      }
      return std::nullopt;
    });
    if (d) return *d;
    record.mechanism = "turn";
    return act_by(env::Action::TurnLeft);
  }

  std::optional<StepOutput> grow_lookahead(const env::Observation& observation, const env::Pose& pose, StepRecord& record) {
    while (lookahead < config.max_lookahead) {
      ++lookahead;
      std::vector<Candidate> wider = planner.local_policies(world(), memory->places, pose, lookahead, observation.collision, seeking_goal());
      if (wider.empty()) continue;
      const Candidate& c = wider[static_cast<std::size_t>(planner.choose(wider, rng).index)];
      record.mechanism = "grow_lookahead";
      record.lookahead = lookahead;
      record.policy = policy_text(c.actions);
      record.info_gain = planner.w1_gain(c.terms);
      if (world().keeps_occupancy_map()) record.map_gain = c.terms.map_gain;
      return act_by(c.actions.front());
    }
    return std::nullopt;
  }

  // Towards the origin of the place the cognitive map visited least recently.
  std::optional<StepOutput> least_recent_place(const env::Pose& pose, StepRecord& record) const {
    const MapMemory& m = *memory;
    const int place = m.place_of(m.cognitive_map.least_recently_visited_neighbour());
    if (place < 0) return std::nullopt;
    const env::Pose target = m.places.place(place).origin;
    const std::optional<Policy> path = world().route_to(pose, env::Vec2{target.x, target.y});
    if (!path || path->empty()) return std::nullopt;
    record.mechanism = "least_recent_place";
    record.policy = policy_text(*path);
    return act_by(path->front());
  }

  // The single action the egocentric model is surest does not collide, forward first.
  StepOutput ego_push(bool collided, StepRecord& record) {
    const bool blocked = forward_blocked(collided);
    record.mechanism = "ego_push";
    return act_by(blocked ? (rng.bernoulli(0.5) ? env::Action::TurnLeft : env::Action::TurnRight) : env::Action::Forward);
  }
};

ActiveAgent::ActiveAgent(const AgentConfig& config, const std::string& ego_checkpoint, const std::string& allo_checkpoint,
                         const std::string& view_checkpoint)
    : s_(std::make_unique<State>(config, ego_checkpoint, allo_checkpoint, view_checkpoint.empty() ? default_view_checkpoint() : view_checkpoint)) {}

ActiveAgent::~ActiveAgent() = default;

void ActiveAgent::begin_episode(const agent::TaskInfo& task, const env::Observation& first) {
  const TileDecodingScope scope(s_->decodes_tiles);
  s_->reset_episode(task, first.odometry);
}

void ActiveAgent::change_task(const agent::TaskInfo& task, const env::Observation& current) {
  State& s = *s_;
  const TileDecodingScope scope(s.decodes_tiles);
  s.task = task;
  if (!task.returned_to_start && !task.relocated) return;
  // The move broke the egocentric model's short-term context, and whatever was planned from the
  // old pose.
  s.ego.reset();
  s.ego_fresh = true;
  s.commitment.clear();
  s.believed_before.reset();  // a move is no step the odometry misreported
  s.memory->on_door = false;  // the last cell is not where we came from
  if (task.returned_to_start) {
    const env::Pose start{0, 0, 0};  // the map frame is the episode's start
    s.memory->anchor(current.odometry, start);
    // Told it stands at its start again, the agent is in the place it first stood in there, not
    // in the one it was carried out of: a route planned from that one, or a link a bump closes
    // from it, would start where the agent is not.
    if (const int start_place = s.memory->places.owner(start.x, start.y); start_place >= 0) s.memory->places.enter(start_place);
  }
  if (task.relocated) {
    s.relocation->moved();
    s.memory->relocated = true;
  }
}

agent::StepOutput ActiveAgent::act(const env::Observation& observation) {
  State& s = *s_;
  // Under the paper preset (and the learned cell reader) no tile reader anywhere in this call may
  // decode: the control path runs on the learned models and the cognitive map alone.
  const TileDecodingScope scope(s.decodes_tiles);
  s.ego.digest(s.ego_fresh ? env::Action::NoOp : observation.action, observation.rgb.data());
  s.ego_fresh = false;
  StepRecord record;
  agent::StepOutput out = s.decide(observation, record);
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
  const cogmap::Pose2 truth = cogmap::grid_pose(true_pose.x, true_pose.y, true_pose.dir);
  cogmap::MapRenderStyle style;
  style.pixels_per_cell = tile_size;
  cogmap::draw_cognitive_map_over(maze, map, cogmap::compose(truth, cogmap::inverse(map.global_pose())), tile_size, style);
}

}  // namespace haif::active
