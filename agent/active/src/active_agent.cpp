#include "haif/active/active_agent.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "free_energy.hpp"
#include "haif/baselines/local_map.hpp"
#include "haif/cogmap/cognitive_map.hpp"
#include "haif/cogmap/map_render.hpp"
#include "haif/core/rng.hpp"
#include "haif/env/view.hpp"
#include "haif/models/ego_imagination.hpp"
#include "haif/models/place_frame.hpp"
#include "haif/models/place_model.hpp"
#include "map_matcher.hpp"
#include "map_relocation.hpp"
#include "places.hpp"
#include "policies.hpp"
#include "haif/active/tile_reader.hpp"

namespace haif::active {
namespace {

using baselines::Occupancy;

constexpr int kViewFloats = env::kViewPixels * env::kViewPixels * 3;

std::string policy_text(const Policy& p) {
  std::string s;
  for (env::Action a : p) s += a == env::Action::Forward ? 'F' : a == env::Action::TurnLeft ? 'L' : a == env::Action::TurnRight ? 'R' : '.';
  return s;
}

double round4(double x) { return std::round(x * 10000.0) / 10000.0; }

// One candidate: a local L-shaped policy or a route to an unexplored edge of the map.
struct Candidate {
  Policy actions;
  std::string kind;  // "local" or "route"
  PolicyTerms terms;
  double free_energy = 0.0;
};

// A settled relocation is rechecked against the map on views that show this many known cells,
// and reopened at most this often per move.
constexpr int kRecheckCells = 6;
constexpr int kMaxRechecks = 2;

}  // namespace

struct ActiveAgent::State {
  AgentConfig config;
  models::EgoImaginer ego;
  mutable models::PlaceModel allo;  // predictions change no belief; pictures ask for them from const code
  TileReader reader;
  Rng rng{0};
  agent::TaskInfo task;

  std::unique_ptr<baselines::LocalMap> map;
  std::set<std::pair<int, int>> free_cells;  // cells the views showed as floor, door or goal
  // The floor colour each floor cell showed (the tile's centre pixel): the occupancy map alone
  // cannot tell a red room from a blue one.
  FloorColours floor_colours;
  std::unique_ptr<Places> places;
  std::unique_ptr<cogmap::CognitiveMap> cognitive_map;
  std::map<int, int> place_of_experience;
  double prior_gain = 0.0;  // allocentric gain of a pose in a place never seen (the prior)

  // Map frame = anchor_map composed with the odometry relative to anchor_odometry.
  env::Pose anchor_odometry;
  env::Pose anchor_map;
  bool pending_relocation = false;
  int rechecks_left = 0;  // doubts the map may reopen after a settled relocation
  MapRelocation relocation;
  bool on_door = false;  // the last trusted pose stood on a door cell
  bool ego_fresh = true;  // the next digest follows a reset: its action led nowhere
  int lookahead = 4;
  int step = 0;
  Policy last_policy;  // the chosen policy and where it started, for pictures
  env::Pose last_pose;
  Policy committed;    // the rest of the chosen policy still to execute
  int committed_left = 0;
  nlohmann::json committed_record;  // the decision that chose it
  std::size_t goals_known = 0;

  State(const AgentConfig& c, const std::string& ego_path, const std::string& allo_path)
      : config(c), ego(ego_path, c.ego_samples, 0), allo(allo_path), relocation(config) {
    const models::Place prior = allo.new_place();
    prior_gain = allo.evaluate(prior, {env::Pose{0, 0, 0}}).info_gain.at(0);
  }

  env::Pose map_pose(const env::Odometry& o) const {
    const env::Pose relative = models::to_place_frame(anchor_odometry, env::Pose{o.x, o.y, o.heading});
    return models::from_place_frame(anchor_map, relative);
  }

  void reset_memory(const env::Odometry& at) {
    map = std::make_unique<baselines::LocalMap>();
    free_cells.clear();
    floor_colours.clear();
    on_door = false;
    places = std::make_unique<Places>(allo, config);
    cogmap::CognitiveMapConfig map_config;
    cognitive_map = std::make_unique<cogmap::CognitiveMap>(map_config);
    place_of_experience.clear();
    anchor_odometry = env::Pose{at.x, at.y, at.heading};
    anchor_map = env::Pose{0, 0, 0};
  }

  MapMatcher matcher() const { return MapMatcher(*map, floor_colours, config.map_colour); }

  void integrate(const std::array<env::Object, 49>& objects, const env::Pose& pose, const std::uint8_t* rgb) {
    map->integrate(objects, pose);
    for (int i = 0; i < env::kViewTiles; ++i) {
      for (int j = 0; j < env::kViewTiles; ++j) {
        const env::Object o = objects[static_cast<std::size_t>(i * env::kViewTiles + j)];
        if (o == env::Object::Floor || o == env::Object::Door || o == env::Object::Goal) {
          const env::Vec2 w = env::view_to_world(pose, i, j);
          free_cells.insert({w.x, w.y});
          // The agent's own cell reads as Empty, so its arrow is never taken for a floor colour.
          if (config.map_colour && o == env::Object::Floor) floor_colours[{w.x, w.y}] = tile_colour(rgb, i, j);
        }
      }
    }
  }

  // Share of the view's cells, known on the map, whose content the map contradicts when the
  // agent stands at `map_pose`: rooms alike in the place model's eyes differ in where their
  // walls, doors, goal and floor colours are.
  double map_disagreement(const std::array<env::Object, 49>& objects, const env::Pose& map_pose, const std::uint8_t* rgb,
                          int* compared_out = nullptr) const {
    const MapAgreement a = matcher().compare(objects, rgb, map_pose);
    if (compared_out != nullptr) *compared_out = a.compared;
    return a.compared == 0 ? config.new_place_disagreement : static_cast<double>(a.contradicted) / a.compared;
  }

  // The map's evidence against one hypothesis on this view: the contradicted share at its pose,
  // or new_place_disagreement for the hypothesis of a place outside the map.
  double hypothesis_disagreement(const std::array<env::Object, 49>& objects, const std::uint8_t* rgb, const Hypothesis& h) const {
    if (h.place < 0 && !h.in_map) return config.new_place_disagreement;
    int compared = 0;
    const double disagreement = map_disagreement(objects, places->hypothesis_map_pose(h), rgb, &compared);
    // A view of nothing the map knows says nothing against a pose; the place-model relocation
    // counts it as a new place's.
    return compared == 0 && config.map_relocation ? 0.0 : disagreement;
  }

  void weigh_by_map(const std::array<env::Object, 49>& objects, const std::uint8_t* rgb) {
    if (config.map_evidence <= 0.0 || !places->lost()) return;
    places->add_evidence([&](const Hypothesis& h) { return config.map_evidence * hypothesis_disagreement(objects, rgb, h); });
  }

  // The place that has stood on most cells of the region around `pose`: known free cells joined
  // without crossing a door, which in these mazes is a room with the corridor ends next to it.
  int region_claimant(const env::Pose& pose) const {
    if (map->at(pose.x, pose.y) == Occupancy::Door) return places->owner(pose.x, pose.y);
    constexpr int kMaxRegionCells = 400;
    std::set<std::pair<int, int>> reached{{pose.x, pose.y}};
    std::vector<std::pair<int, int>> frontier{{pose.x, pose.y}};
    std::map<int, int> stood;  // place -> cells of the region it first stood on
    for (std::size_t k = 0; k < frontier.size() && static_cast<int>(reached.size()) < kMaxRegionCells; ++k) {
      const auto [x, y] = frontier[k];
      const int owner = places->owner(x, y);
      if (owner >= 0) ++stood[owner];
      for (const env::Vec2 d : env::kDirectionVectors) {
        const std::pair<int, int> q{x + d.x, y + d.y};
        const Occupancy o = map->at(q.first, q.second);
        if ((o != Occupancy::Free && o != Occupancy::Goal) || !reached.insert(q).second) continue;
        frontier.push_back(q);
      }
    }
    int best = -1, most = 0;
    for (const auto& [place, cells] : stood) {
      if (cells > most) best = place, most = cells;
    }
    return best;
  }

  void feed_cognitive_map(const env::Pose& pose, int place) {
    cogmap::PlaceObservation observation;
    observation.descriptor.assign(static_cast<std::size_t>(config.max_places), 0.0f);
    observation.descriptor[static_cast<std::size_t>(place % config.max_places)] = 1.0f;
    const env::Pose local = places->local(place, pose);
    observation.local_pose = cogmap::Pose2{static_cast<double>(local.x), static_cast<double>(local.y), cogmap::wrap_angle(local.dir * cogmap::kPi / 2)};
    const cogmap::Pose2 odometry{static_cast<double>(pose.x), static_cast<double>(pose.y), cogmap::wrap_angle(pose.dir * cogmap::kPi / 2)};
    const cogmap::StepResult r = cognitive_map->on_step(odometry, observation);
    if (r.experience >= 0) place_of_experience.emplace(r.experience, place);
  }

  bool preferred(const std::array<float, 3>& rgb) const {
    for (int c = 0; c < 3; ++c) {
      if (rgb[static_cast<std::size_t>(c)] < config.goal_colour_min[static_cast<std::size_t>(c)] ||
          rgb[static_cast<std::size_t>(c)] > config.goal_colour_max[static_cast<std::size_t>(c)])
        return false;
    }
    return true;
  }

  bool shows_preferred(const float* view) const {
    for (int i = 0; i < env::kViewTiles; ++i)
      for (int j = 0; j < env::kViewTiles; ++j)
        if (preferred(tile_mean(view, i, j))) return true;
    return false;
  }

  // View cells of unknown content that a view from `p` would show (LocalMap::visible_from: no
  // cell the real view would show is missed, so a pose that promises cells always delivers at
  // least one of them).
  std::uint64_t unknown_in_view(const env::Pose& p) const {
    std::uint64_t unknown = 0;
    for (int j = 0; j < env::kViewTiles; ++j) {
      for (int i = 0; i < env::kViewTiles; ++i) {
        const env::Vec2 w = env::view_to_world(p, i, j);
        if (map->at(w.x, w.y) == Occupancy::Unknown) unknown |= std::uint64_t{1} << env::EgoView::index(i, j);
      }
    }
    return map->visible_from(p) & unknown;
  }

  // Cells of unknown content that the views along `policy` might show, each counted once, per
  // action: an upper bound where a view cell counts unless a known wall lies on the straight line
  // to it, so the cells behind doors and round corners draw the agent towards them. (Measured on
  // validation mazes 99200..99219, 3x4 and 4x5: with the exact occlusion of unknown_in_view here
  // instead, the median steps over the oracle rose from 1.20 to 1.46.)
  double map_gain(const env::Pose& start, const Policy& policy) const {
    std::set<std::pair<int, int>> revealed;
    for (const env::Pose& p : policy_poses(start, policy)) {
      for (int i = 0; i < env::kViewTiles; ++i) {
        for (int j = 0; j < env::kViewTiles; ++j) {
          const env::Vec2 w = env::view_to_world(p, i, j);
          if (map->at(w.x, w.y) == Occupancy::Unknown && in_line_of_sight(p, i, j)) revealed.insert({w.x, w.y});
        }
      }
    }
    return static_cast<double>(revealed.size()) / std::max<std::size_t>(policy.size(), 1);
  }

  bool in_line_of_sight(const env::Pose& p, int i, int j) const {
    // Samples the segment from the agent's cell (3, 6) to (i, j) in view coordinates.
    const int steps = std::max(std::abs(i - 3), std::abs(j - 6));
    for (int k = 1; k < steps; ++k) {
      const double t = static_cast<double>(k) / steps;
      const int vi = static_cast<int>(std::lround(3 + (i - 3) * t)), vj = static_cast<int>(std::lround(6 + (j - 6) * t));
      const env::Vec2 w = env::view_to_world(p, vi, vj);
      if (map->at(w.x, w.y) == Occupancy::Blocked) return false;
    }
    return true;
  }

  // Allocentric terms of every candidate: each pose is asked of the place that owns its cell, of
  // the prior once the path has crossed a door into cells no place owns, else of the current place.
  void score_allocentric(std::vector<Candidate>& candidates, const env::Pose& pose) {
    if (config.w_allo_model_gain <= 0.0 && !(task.task == agent::Task::ReachGoal && config.w_allo_preference > 0.0)) {
      for (Candidate& c : candidates) c.terms.allo_gain = map_gain(pose, c.actions);
      return;  // the model's evaluation would enter G with weight 0: ask it nothing
    }
    const int current = places->current();
    std::map<int, std::vector<env::Pose>> asked;       // place -> local poses
    std::map<int, std::map<std::tuple<int, int, int>, int>> index;
    struct Ref {
      int place;  // -1: prior
      int slot;
    };
    std::vector<std::vector<Ref>> refs(candidates.size());
    for (std::size_t c = 0; c < candidates.size(); ++c) {
      bool crossed_door = false;
      for (const env::Pose& p : policy_poses(pose, candidates[c].actions)) {
        if (map->at(p.x, p.y) == Occupancy::Door) crossed_door = true;
        int place = places->owner(p.x, p.y);
        if (place < 0) place = crossed_door ? -1 : current;
        if (place < 0) {
          refs[c].push_back({-1, 0});
          continue;
        }
        const env::Pose local = places->local(place, p);
        auto& slots = index[place];
        const auto key = std::make_tuple(local.x, local.y, local.dir);
        auto it = slots.find(key);
        if (it == slots.end()) {
          it = slots.emplace(key, static_cast<int>(asked[place].size())).first;
          asked[place].push_back(local);
        }
        refs[c].push_back({place, it->second});
      }
    }
    std::map<int, models::PlaceEvaluation> evaluations;
    std::map<int, std::vector<char>> shows;
    const bool want_preference = task.task == agent::Task::ReachGoal && config.w_allo_preference > 0.0;
    for (auto& [place, poses] : asked) {
      models::PlaceEvaluation e = allo.evaluate(places->place(place).belief, poses);
      if (want_preference) {
        std::vector<char>& s = shows[place];
        s.resize(poses.size());
        for (std::size_t k = 0; k < poses.size(); ++k) s[k] = shows_preferred(e.views.data() + k * kViewFloats);
      }
      evaluations.emplace(place, std::move(e));
    }
    for (std::size_t c = 0; c < candidates.size(); ++c) {
      double gain = 0.0, preference = 0.0;
      for (const Ref& r : refs[c]) {
        if (r.place < 0) {
          gain += prior_gain;
          continue;
        }
        gain += evaluations.at(r.place).info_gain[static_cast<std::size_t>(r.slot)];
        if (want_preference && shows.at(r.place)[static_cast<std::size_t>(r.slot)]) preference += 1.0;
      }
      const double n = std::max<std::size_t>(refs[c].size(), 1);
      candidates[c].terms.allo_model_gain = gain / n;
      candidates[c].terms.allo_preference = preference / n;
      candidates[c].terms.allo_gain = map_gain(pose, candidates[c].actions);
    }
  }

  // Local policies, truncated at the first predicted collision, with their egocentric terms.
  std::vector<Candidate> local_candidates(const env::Observation& observation, const env::Pose& pose, int lookahead_now) {
    const std::vector<Policy> policies = l_shaped_policies(lookahead_now, config.backward_quadrants);
    const bool want_views = config.w_ego_preference > 0.0 && task.task == agent::Task::ReachGoal;
    const bool imagine = config.collision_check || config.w_ego_gain > 0.0 || want_views;
    models::Imagination im;
    if (imagine) im = ego.imagine(policies, want_views);
    std::vector<Candidate> out;
    std::set<Policy> seen;
    for (std::size_t k = 0; k < policies.size(); ++k) {
      const int length = static_cast<int>(policies[k].size());
      int keep = config.collision_check ? im.first_collision(static_cast<int>(k), length) : length;
      // A wall the views have already shown is not a prediction: no policy walks into it.
      env::Pose walker = pose;
      for (int t = 0; t < keep; ++t) {
        const env::Pose next = advance(walker, policies[k][static_cast<std::size_t>(t)]);
        if (policies[k][static_cast<std::size_t>(t)] == env::Action::Forward && map->at(next.x, next.y) == Occupancy::Blocked) {
          keep = t;
          break;
        }
        walker = next;
      }
      Policy p(policies[k].begin(), policies[k].begin() + keep);
      // A real collision always invalidates the plan: the wall is in front now.
      if (observation.collision && !p.empty() && p.front() == env::Action::Forward) p.clear();
      while (!p.empty() && p.back() != env::Action::Forward) p.pop_back();
      if (p.empty() || !seen.insert(p).second) continue;
      Candidate c;
      c.actions = p;
      c.kind = "local";
      if (imagine) {
        double gain = 0.0, preference = 0.0;
        for (int t = 0; t < keep && t < im.steps; ++t) {
          gain += im.info_gain[k * static_cast<std::size_t>(im.steps) + static_cast<std::size_t>(t)];
          if (want_views) {
            const float* view = im.views.data() + (k * static_cast<std::size_t>(im.steps) + static_cast<std::size_t>(t)) * kViewFloats;
            if (shows_preferred(view)) preference += 1.0;
          }
        }
        c.terms.ego_gain = gain / std::max(keep, 1);
        c.terms.ego_preference = preference / std::max(keep, 1);
      }
      out.push_back(std::move(c));
    }
    return out;
  }

  // Unknown cells a view from `p` would certainly show (routes and `finished` ask this: a target
  // that promised cells through leaks in the straight-line test would be chased for ever).
  int revealed_from(const env::Pose& p) const { return __builtin_popcountll(unknown_in_view(p)); }

  // Routes over known free cells to the nearest poses whose view would show unknown cells, far
  // enough apart to be different choices.
  std::vector<Candidate> route_candidates(const env::Pose& pose) const {
    std::vector<Candidate> out;
    std::vector<env::Vec2> targets;
    const baselines::LocalMap& m = *map;
    for (int k = 0; k < config.route_candidates; ++k) {
      const auto path = m.plan(pose, [&](const env::Pose& p) {
        if (p == pose) return false;
        for (const env::Vec2& t : targets) {
          if (std::abs(t.x - p.x) + std::abs(t.y - p.y) <= 2) return false;
        }
        return revealed_from(p) > 0;
      });
      if (!path) break;
      const std::vector<env::Pose> poses = policy_poses(pose, *path);
      targets.push_back({poses.back().x, poses.back().y});
      Candidate c;
      c.actions = *path;
      c.kind = "route";
      out.push_back(std::move(c));
    }
    return out;
  }

  bool frontier_left(const env::Pose& pose) const {
    return revealed_from(pose) > 0 || map->plan(pose, [&](const env::Pose& p) { return revealed_from(p) > 0; }).has_value();
  }
};

ActiveAgent::ActiveAgent(const AgentConfig& config, const std::string& ego_checkpoint, const std::string& allo_checkpoint)
    : s_(std::make_unique<State>(config, ego_checkpoint, allo_checkpoint)) {}

ActiveAgent::~ActiveAgent() = default;

void ActiveAgent::begin_episode(const agent::TaskInfo& task, const env::Observation& first) {
  State& s = *s_;
  s.task = task;
  s.rng = Rng(task.seed);
  s.ego.reset();
  s.ego_fresh = true;
  s.reset_memory(first.odometry);
  s.pending_relocation = false;
  s.lookahead = s.config.lookahead;
  s.step = 0;
}

void ActiveAgent::change_task(const agent::TaskInfo& task, const env::Observation& current) {
  State& s = *s_;
  s.task = task;
  if (task.returned_to_start || task.relocated) {
    // The move broke the egocentric model's short-term context.
    s.ego.reset();
    s.ego_fresh = true;
  }
  if (task.returned_to_start) {
    s.anchor_odometry = env::Pose{current.odometry.x, current.odometry.y, current.odometry.heading};
    s.anchor_map = env::Pose{0, 0, 0};
  }
  if (task.relocated) {
    s.pending_relocation = true;
    s.rechecks_left = kMaxRechecks;
  }
  if (task.relocated || task.returned_to_start) s.on_door = false;  // the last cell is not where we came from
}

agent::StepOutput ActiveAgent::act(const env::Observation& observation) {
  State& s = *s_;
  ++s.step;
  const std::uint8_t* rgb = observation.rgb.data();
  s.ego.digest(s.ego_fresh ? env::Action::NoOp : observation.action, rgb);
  s.ego_fresh = false;
  const std::array<env::Object, 49> objects = s.reader.read(rgb);

  agent::StepOutput out;
  nlohmann::json d;

  // --- lost: (place, pose) hypotheses and G_doubt ---
  if (s.pending_relocation) {
    s.pending_relocation = false;
    std::vector<env::Vec2> cells;
    for (const auto& [x, y] : s.free_cells) cells.push_back({x, y});
    if (s.config.map_relocation) {
      // A pose's place is the one that stood on its cell, else the one that claims its region.
      const auto place_of = [&s](const env::Pose& p) {
        const int owner = s.places->owner(p.x, p.y);
        return owner >= 0 ? owner : s.region_claimant(p);
      };
      s.relocation.begin(*s.places, s.matcher(), objects, rgb, cells, place_of);
    } else {
      s.places->begin_doubt(rgb, cells);
    }
    s.weigh_by_map(objects, rgb);
  } else if (s.places->lost()) {
    s.places->follow(observation.action, observation.collision, rgb);
    if (observation.collision && s.config.map_relocation) s.relocation.bumped(*s.places, *s.map);
    s.weigh_by_map(objects, rgb);
  }
  if (s.places->lost()) {
    std::optional<env::Action> map_action;
    std::optional<double> separation;
    std::optional<Places::Resolution> resolved;
    if (s.config.map_relocation) {
      map_action = s.relocation.next_action(*s.places, s.matcher(), observation.odometry, observation.collision, &separation);
      if (!map_action) resolved = s.places->settle();
    } else {
      resolved = s.places->try_resolve();
    }
    if (resolved) {
      if (resolved->place >= 0 || resolved->in_map) {
        // Re-anchor odometry so that the agent stands where the winning hypothesis puts it.
        s.anchor_odometry = env::Pose{observation.odometry.x, observation.odometry.y, observation.odometry.heading};
        s.anchor_map = resolved->map_pose;
        s.cognitive_map->set_lost(true);
        d["relocalised"] = s.places->current();
      } else {
        s.reset_memory(observation.odometry);
        d["relocalised"] = "new_map";
      }
    } else {
      nlohmann::json hyps = nlohmann::json::array();
      std::map<int, double> by_place;
      for (const Hypothesis& h : s.places->hypotheses()) {
        by_place[h.place] += h.probability;
        nlohmann::json hyp = {{"place", h.place}, {"x", h.local.x}, {"y", h.local.y}, {"dir", h.local.dir}, {"p", round4(h.probability)}};
        if (h.place >= 0 || h.in_map) {
          const env::Pose m = s.places->hypothesis_map_pose(h);
          hyp["map"] = {m.x, m.y, m.dir};
          hyp["map_disagreement"] = round4(s.hypothesis_disagreement(objects, rgb, h));
        }
        hyps.push_back(std::move(hyp));
      }
      nlohmann::json probabilities = nlohmann::json::object();
      for (const auto& [p, prob] : by_place) probabilities[std::to_string(p)] = round4(prob);
      if (map_action) {
        out.action = *map_action;
        Policy shown{*map_action};
        shown.insert(shown.end(), s.relocation.plan().begin(), s.relocation.plan().end());
        d["policy"] = policy_text(shown);
        if (separation) d["separation"] = round4(*separation);
      } else {
        std::vector<env::Action> actions = {env::Action::Forward, env::Action::TurnLeft, env::Action::TurnRight};
        const models::Imagination im = s.ego.imagine({{env::Action::Forward}}, false);
        if (observation.collision || im.collision(0, 0) > s.config.collision_threshold) actions.erase(actions.begin());
        double best_g = 1e300;
        env::Action best = env::Action::TurnLeft;
        for (env::Action a : actions) {
          const double g = s.places->doubt_free_energy(a);
          if (g < best_g) best_g = g, best = a;
        }
        out.action = best;
        d["G"] = round4(best_g);
      }
      d["mechanism"] = "doubt";
      d["lost"] = true;
      d["hypotheses"] = hyps;
      d["place"] = s.places->hypotheses().empty() ? -1 : s.places->hypotheses().front().place;
      d["place_probabilities"] = probabilities;
      out.diagnostics = d;
      return out;
    }
  }

  // --- perception and memory, in the map frame ---
  const env::Pose pose = s.map_pose(observation.odometry);
  if (s.rechecks_left > 0 && s.config.relocation_recheck > 0.0) {
    // A settled relocation the map contradicts (walls, doors or floor colour where the map
    // remembers otherwise) was a look-alike room: doubt again from the next view.
    int compared = 0;
    const double disagreement = s.map_disagreement(objects, pose, rgb, &compared);
    if (compared >= kRecheckCells && disagreement > s.config.relocation_recheck) {
      --s.rechecks_left;
      s.pending_relocation = true;
      d["recheck"] = round4(disagreement);
    }
  }
  s.integrate(objects, pose, rgb);
  const bool came_through_door = s.on_door && s.map->at(pose.x, pose.y) != Occupancy::Door;
  s.on_door = s.map->at(pose.x, pose.y) == Occupancy::Door;
  const PlaceUpdate place = s.places->observe(rgb, pose, s.step, s.region_claimant(pose), came_through_door);
  s.feed_cognitive_map(pose, place.place);
  if (!s.map->goals().empty()) s.cognitive_map->remember_observation("goal");
  d["believed"] = {{"x", pose.x}, {"y", pose.y}, {"dir", pose.dir}};
  d["place"] = place.place;
  d["place_probabilities"] = {{std::to_string(place.place), 1.0}};
  d["place_error"] = round4(place.error);
  if (place.created) d["place_event"] = "new";
  if (place.recognised) d["place_event"] = "recognised";
  d["experience"] = s.cognitive_map->current();

  // --- goal seen: the shortest known route ---
  if (s.task.task == agent::Task::ReachGoal && !s.map->goals().empty()) {
    const baselines::LocalMap& m = *s.map;
    const auto path = m.plan(pose, [&m](const env::Pose& p) { return m.at(p.x, p.y) == Occupancy::Goal; });
    if (path) {
      if (path->empty()) {
        out.finished = true;
        d["mechanism"] = "goal_reached";
      } else {
        out.action = path->front();
        d["mechanism"] = "goal_route";
        d["policy"] = policy_text(*path);
        nlohmann::json route = nlohmann::json::array();
        const std::vector<int> goal_places = s.cognitive_map->places_with_observation("goal");
        if (!goal_places.empty()) {
          for (int e : s.cognitive_map->route_to(goal_places.front()).places) route.push_back(e);
        }
        d["place_route"] = route;
      }
      out.diagnostics = d;
      return out;
    }
  }

  // --- the chosen policy goes on unless something it did not expect happened ---
  const bool new_goal = s.map->goals().size() != s.goals_known;
  s.goals_known = s.map->goals().size();
  if (!s.committed.empty() && s.committed_left > 0 && !observation.collision && !place.created && !place.recognised && !new_goal) {
    const env::Action next = s.committed.front();
    const env::Pose ahead = advance(pose, env::Action::Forward);
    const bool wall_ahead = next == env::Action::Forward && !s.map->passable(ahead.x, ahead.y) && s.map->at(ahead.x, ahead.y) != Occupancy::Unknown;
    if (!wall_ahead) {
      s.committed.erase(s.committed.begin());
      --s.committed_left;
      out.action = next;
      for (const auto& [key, value] : s.committed_record.items()) d[key] = value;
      d["continued"] = true;
      out.diagnostics = d;
      return out;
    }
  }
  s.committed.clear();
  s.last_policy.clear();

  // --- expected free energy over local policies, then routes when nothing local is worth it ---
  std::vector<Candidate> candidates = s.local_candidates(observation, pose, s.lookahead);
  s.score_allocentric(candidates, pose);
  double best_local_gain = 0.0;
  for (const Candidate& c : candidates) {
    best_local_gain = std::max(best_local_gain, s.config.w_allo_gain > 0.0 ? c.terms.allo_gain : c.terms.allo_model_gain);
  }
  if (best_local_gain < s.config.stuck_gain) {
    // Nothing near is worth seeing: the routes to what is left replace the local policies, whose
    // only pull would be the egocentric gain (measured: agents wandered on it to the budget).
    std::vector<Candidate> routes = s.route_candidates(pose);
    if (!routes.empty()) {
      s.score_allocentric(routes, pose);
      candidates = std::move(routes);
    }
  }
  if (!candidates.empty()) {
    std::vector<double> g;
    for (Candidate& c : candidates) g.push_back(c.free_energy = expected_free_energy(c.terms, s.config));
    const std::vector<double> p = policy_probabilities(g, s.config.gamma);
    const int chosen = choose_policy(p, s.config.sample_policy, s.rng);
    const Candidate& c = candidates[static_cast<std::size_t>(chosen)];
    const bool nothing_to_learn = c.kind == "local" && best_local_gain < s.config.stuck_gain && !s.frontier_left(pose);
    if (nothing_to_learn && s.task.task == agent::Task::Explore) {
      out.finished = true;
      d["mechanism"] = "finished";
      out.diagnostics = d;
      return out;
    }
    out.action = c.actions.front();
    s.last_policy = c.actions;
    s.last_pose = pose;
    s.lookahead = s.config.lookahead;
    d["mechanism"] = "efe";
    d["policy"] = policy_text(c.actions);
    d["policy_kind"] = c.kind;
    d["G"] = round4(c.free_energy);
    d["P"] = round4(p[static_cast<std::size_t>(chosen)]);
    d["info_gain"] = round4(c.terms.allo_gain);
    d["model_gain"] = round4(c.terms.allo_model_gain);
    d["ego_gain"] = round4(c.terms.ego_gain);
    d["preference"] = round4(c.terms.allo_preference + c.terms.ego_preference);
    d["policies"] = candidates.size();
    s.committed.assign(c.actions.begin() + 1, c.actions.end());
    s.committed_left = s.config.commit_steps - 1;
    s.committed_record = {{"mechanism", "efe"}, {"policy", d["policy"]}, {"policy_kind", c.kind}, {"G", d["G"]}, {"info_gain", d["info_gain"]}};
    out.diagnostics = d;
    return out;
  }

  // --- stuck: the authors' fallbacks, in the configured order ---
  if (!s.frontier_left(pose) && s.task.task == agent::Task::Explore) {
    out.finished = true;
    d["mechanism"] = "finished";
    out.diagnostics = d;
    return out;
  }
  for (const std::string& fallback : s.config.fallbacks) {
    if (fallback == "grow_lookahead" && s.lookahead < s.config.max_lookahead) {
      while (s.lookahead < s.config.max_lookahead) {
        ++s.lookahead;
        std::vector<Candidate> wider = s.local_candidates(observation, pose, s.lookahead);
        if (wider.empty()) continue;
        s.score_allocentric(wider, pose);
        std::vector<double> g;
        for (Candidate& c : wider) g.push_back(c.free_energy = expected_free_energy(c.terms, s.config));
        const std::vector<double> p = policy_probabilities(g, s.config.gamma);
        const Candidate& c = wider[static_cast<std::size_t>(choose_policy(p, s.config.sample_policy, s.rng))];
        out.action = c.actions.front();
        d["mechanism"] = "grow_lookahead";
        d["lookahead"] = s.lookahead;
        d["policy"] = policy_text(c.actions);
        d["info_gain"] = round4(c.terms.allo_gain);
        out.diagnostics = d;
        return out;
      }
    }
    if (fallback == "least_recent_place") {
      const int e = s.cognitive_map->least_recently_visited_neighbour();
      const auto it = s.place_of_experience.find(e);
      if (it != s.place_of_experience.end()) {
        const env::Pose target = s.places->place(it->second).origin;
        const auto path = s.map->plan(pose, [&](const env::Pose& p) { return p.x == target.x && p.y == target.y; });
        if (path && !path->empty()) {
          out.action = path->front();
          d["mechanism"] = "least_recent_place";
          d["policy"] = policy_text(*path);
          out.diagnostics = d;
          return out;
        }
      }
    }
    if (fallback == "ego_push") {
      // The single action the egocentric model is surest does not collide, forward first.
      const models::Imagination im = s.ego.imagine({{env::Action::Forward}}, false);
      const bool blocked = observation.collision || im.collision(0, 0) > s.config.collision_threshold;
      out.action = blocked ? (s.rng.bernoulli(0.5) ? env::Action::TurnLeft : env::Action::TurnRight) : env::Action::Forward;
      d["mechanism"] = "ego_push";
      out.diagnostics = d;
      return out;
    }
  }
  out.action = env::Action::TurnLeft;
  d["mechanism"] = "turn";
  out.diagnostics = d;
  return out;
}

std::vector<ImageRGB> ActiveAgent::imagined_views(int count) const {
  const State& s = *s_;
  std::vector<ImageRGB> out;
  if (s.last_policy.empty() || s.places->current() < 0 || s.places->lost()) return out;
  std::vector<env::Pose> poses;
  for (const env::Pose& p : policy_poses(s.last_pose, s.last_policy)) {
    if (static_cast<int>(poses.size()) == count) break;
    poses.push_back(s.places->local(s.places->current(), p));
  }
  const std::vector<float> views = s.allo.predict(s.places->place(s.places->current()).belief, poses);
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
  return cogmap::render_cognitive_map(*s_->cognitive_map, style);
}

}  // namespace haif::active
