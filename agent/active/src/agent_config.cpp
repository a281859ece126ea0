#include "haif/active/agent_config.hpp"

#include <algorithm>

#include "haif/core/config.hpp"
#include "haif/core/error.hpp"
#include "haif/core/hash.hpp"

namespace haif::active {
namespace {

const std::vector<std::string> kFallbacks = {"grow_lookahead", "least_recent_place", "ego_push"};

void require(bool ok, const std::string& key, const std::string& message) {
  if (!ok) throw ConfigError("agent." + key + ": " + message);
}

}  // namespace

void AgentConfig::validate() const {
  require(preset == "haif" || preset == "authors", "preset", "expected \"haif\" or \"authors\", got \"" + preset + "\"");
  require(lookahead >= 1 && lookahead <= 10, "lookahead", "expected 1..10, got " + std::to_string(lookahead));
  require(max_lookahead >= lookahead && max_lookahead <= 12, "max_lookahead", "expected lookahead..12, got " + std::to_string(max_lookahead));
  require(collision_threshold > 0.0 && collision_threshold < 1.0, "collision_threshold", "expected a probability in (0, 1)");
  require(commit_steps >= 1 && commit_steps <= 32, "commit_steps", "expected 1..32, got " + std::to_string(commit_steps));
  require(ego_samples >= 1 && ego_samples <= 32, "ego_samples", "expected 1..32, got " + std::to_string(ego_samples));
  for (const auto& [key, w] : {std::pair<const char*, double>{"w_allo_gain", w_allo_gain}, {"w_allo_model_gain", w_allo_model_gain}, {"w_ego_gain", w_ego_gain},
                               {"w_allo_preference", w_allo_preference}, {"w_ego_preference", w_ego_preference}}) {
    require(w >= 0.0, key, "a weight must be >= 0");
  }
  require(gamma > 0.0, "gamma", "expected > 0");
  require(stuck_gain >= 0.0, "stuck_gain", "expected >= 0");
  require(route_candidates >= 1 && route_candidates <= 32, "route_candidates", "expected 1..32");
  require(boundary_error > 0.0 && boundary_error < 1.0, "boundary_error", "expected a mean squared error in (0, 1)");
  require(recognition_error > 0.0 && recognition_error < 1.0, "recognition_error", "expected a mean squared error in (0, 1)");
  require(min_place_views >= 1, "min_place_views", "expected >= 1");
  require(doubt_temperature > 0.0, "doubt_temperature", "expected > 0");
  require(doubt_poses_per_place >= 1 && doubt_poses_per_place <= 64, "doubt_poses_per_place", "expected 1..64");
  require(doubt_confidence > 0.5 && doubt_confidence < 1.0, "doubt_confidence", "expected (0.5, 1)");
  require(max_doubt_steps >= 1, "max_doubt_steps", "expected >= 1");
  require(map_evidence >= 0.0, "map_evidence", "expected >= 0");
  require(relocation_recheck >= 0.0 && relocation_recheck <= 1.0, "relocation_recheck", "expected 0..1");
  require(relocation_lookahead >= 1 && relocation_lookahead <= 12, "relocation_lookahead", "expected 1..12");
  require(relocation_margin >= 0.0, "relocation_margin", "expected >= 0");
  require(relocation_hypotheses >= 1 && relocation_hypotheses <= 512, "relocation_hypotheses", "expected 1..512");
  require(new_place_disagreement >= 0.0 && new_place_disagreement <= 1.0, "new_place_disagreement", "expected a share in [0, 1]");
  for (const auto& f : fallbacks) {
    require(std::find(kFallbacks.begin(), kFallbacks.end(), f) != kFallbacks.end(), "fallbacks",
            "unknown fallback \"" + f + "\" (known: grow_lookahead, least_recent_place, ego_push)");
  }
  require(goal_colour_min.size() == 3 && goal_colour_max.size() == 3, "goal_colour_min", "colour ranges take 3 values (RGB)");
  require(max_places >= 2 && max_places <= 4096, "max_places", "expected 2..4096");
}

nlohmann::json AgentConfig::to_json() const {
  return {{"preset", preset},
          {"lookahead", lookahead},
          {"max_lookahead", max_lookahead},
          {"backward_quadrants", backward_quadrants},
          {"collision_check", collision_check},
          {"collision_threshold", collision_threshold},
          {"ego_samples", ego_samples},
          {"commit_steps", commit_steps},
          {"w_allo_gain", w_allo_gain},
          {"w_allo_model_gain", w_allo_model_gain},
          {"w_ego_gain", w_ego_gain},
          {"w_allo_preference", w_allo_preference},
          {"w_ego_preference", w_ego_preference},
          {"gamma", gamma},
          {"sample_policy", sample_policy},
          {"stuck_gain", stuck_gain},
          {"route_candidates", route_candidates},
          {"boundary_error", boundary_error},
          {"recognition_error", recognition_error},
          {"remembered_places", remembered_places},
          {"min_place_views", min_place_views},
          {"door_boundary", door_boundary},
          {"doubt_poses_per_place", doubt_poses_per_place},
          {"doubt_temperature", doubt_temperature},
          {"doubt_confidence", doubt_confidence},
          {"max_doubt_steps", max_doubt_steps},
          {"map_evidence", map_evidence},
          {"map_colour", map_colour},
          {"relocation_recheck", relocation_recheck},
          {"map_relocation", map_relocation},
          {"relocation_lookahead", relocation_lookahead},
          {"relocation_margin", relocation_margin},
          {"relocation_hypotheses", relocation_hypotheses},
          {"new_place_disagreement", new_place_disagreement},
          {"fallbacks", fallbacks},
          {"goal_colour_min", goal_colour_min},
          {"goal_colour_max", goal_colour_max},
          {"max_places", max_places}};
}

AgentConfig AgentConfig::preset_named(const std::string& name) {
  AgentConfig c;
  if (name == "haif") return c;
  if (name == "authors") {
    c.preset = "authors";
    c.lookahead = 5;
    c.max_lookahead = 8;
    c.w_allo_gain = 0.0;
    c.w_allo_model_gain = 1.0;
    c.stuck_gain = 0.0;
    c.w_ego_gain = 0.0;
    c.w_allo_preference = 0.0;
    c.w_ego_preference = 0.0;
    c.gamma = 100.0;  // the code's curiosity temperature
    c.boundary_error = 0.05;
    c.map_evidence = 0.0;     // the authors weigh hypotheses by the place model alone
    c.map_colour = false;
    c.relocation_recheck = 0.0;
    c.map_relocation = false;
    c.doubt_poses_per_place = 3;
    c.commit_steps = 1;
    return c;
  }
  throw ConfigError("agent.preset: expected \"haif\" or \"authors\", got \"" + name + "\"");
}

AgentConfig AgentConfig::from_json(const nlohmann::json& object, const std::string& where, AgentConfig c) {
  ConfigReader r(object, where);
  r.read("preset", c.preset);
  r.read("lookahead", c.lookahead);
  r.read("max_lookahead", c.max_lookahead);
  r.read("backward_quadrants", c.backward_quadrants);
  r.read("collision_check", c.collision_check);
  r.read("collision_threshold", c.collision_threshold);
  r.read("ego_samples", c.ego_samples);
  r.read("commit_steps", c.commit_steps);
  r.read("w_allo_gain", c.w_allo_gain);
  r.read("w_allo_model_gain", c.w_allo_model_gain);
  r.read("w_ego_gain", c.w_ego_gain);
  r.read("w_allo_preference", c.w_allo_preference);
  r.read("w_ego_preference", c.w_ego_preference);
  r.read("gamma", c.gamma);
  r.read("sample_policy", c.sample_policy);
  r.read("stuck_gain", c.stuck_gain);
  r.read("route_candidates", c.route_candidates);
  r.read("boundary_error", c.boundary_error);
  r.read("recognition_error", c.recognition_error);
  r.read("remembered_places", c.remembered_places);
  r.read("min_place_views", c.min_place_views);
  r.read("door_boundary", c.door_boundary);
  r.read("doubt_poses_per_place", c.doubt_poses_per_place);
  r.read("doubt_temperature", c.doubt_temperature);
  r.read("doubt_confidence", c.doubt_confidence);
  r.read("max_doubt_steps", c.max_doubt_steps);
  r.read("map_evidence", c.map_evidence);
  r.read("map_colour", c.map_colour);
  r.read("relocation_recheck", c.relocation_recheck);
  r.read("map_relocation", c.map_relocation);
  r.read("relocation_lookahead", c.relocation_lookahead);
  r.read("relocation_margin", c.relocation_margin);
  r.read("relocation_hypotheses", c.relocation_hypotheses);
  r.read("new_place_disagreement", c.new_place_disagreement);
  r.read("fallbacks", c.fallbacks);
  r.read("goal_colour_min", c.goal_colour_min);
  r.read("goal_colour_max", c.goal_colour_max);
  r.read("max_places", c.max_places);
  r.finish();
  c.validate();
  return c;
}

AgentConfig load_agent_config(const std::string& path, const std::vector<std::string>& overrides) {
  nlohmann::json merged = nlohmann::json::object();
  std::string where = "agent";
  if (!path.empty()) {
    const nlohmann::json file = load_json_file(path);
    if (!file.is_object()) throw ConfigError(path + ": expected a JSON object");
    merged = file.contains("agent") ? file.at("agent") : file;
    if (file.contains("agent") && file.size() != 1) throw ConfigError(path + ": only an \"agent\" section is expected beside it");
    where = path + ": agent";
    if (!merged.is_object()) throw ConfigError(where + ": expected a JSON object");
  }
  for (const auto& item : overrides) {
    const auto eq = item.find('=');
    if (eq == std::string::npos || eq == 0) throw UsageError("--set: expected key=value, got '" + item + "'");
    const std::string key = item.substr(0, eq), text = item.substr(eq + 1);
    nlohmann::json value = nlohmann::json::parse(text, nullptr, false);
    if (value.is_discarded()) value = text;
    merged[key] = value;
  }
  const std::string preset = merged.contains("preset") && merged["preset"].is_string() ? merged["preset"].get<std::string>() : "haif";
  return AgentConfig::from_json(merged, where, AgentConfig::preset_named(preset));
}

std::string config_fingerprint(const nlohmann::json& options) { return sha256_hex(options.dump()).substr(0, 10); }

}  // namespace haif::active
