#include "haif/sweep/spec.hpp"

#include <filesystem>
#include <set>

#include "haif/core/config.hpp"
#include "haif/core/error.hpp"
#include "haif/core/hash.hpp"
#include "haif/env/maze_config.hpp"
#include "haif/eval/suite.hpp"
#include "haif/perturb/perturb_spec.hpp"

namespace haif::sweep {
namespace {

constexpr int kIdentityFormat = 1;

std::string absolute(const std::string& path) { return std::filesystem::absolute(path).lexically_normal().string(); }

void require_file(const std::string& path, const std::string& where) {
  if (!std::filesystem::is_regular_file(path)) throw ConfigError(where + ": no such file: " + path);
}

std::string label_of(const nlohmann::json& value) { return value.is_string() ? value.get<std::string>() : value.dump(); }

// "AGENT:KEY" -> {AGENT, KEY}; a plain key -> {"", KEY}.
std::pair<std::string, std::string> split_scope(const std::string& key) {
  const auto colon = key.find(':');
  if (colon == std::string::npos) return {"", key};
  return {key.substr(0, colon), key.substr(colon + 1)};
}

void check_override_keys(const nlohmann::json& overrides, const std::string& where, const std::set<std::string>& agents) {
  for (const auto& item : overrides.items()) {
    const auto [agent, key] = split_scope(item.key());
    if (key.empty()) throw ConfigError(where + "." + item.key() + ": empty option name");
    if (!agent.empty() && !agents.count(agent)) {
      throw ConfigError(where + "." + item.key() + ": '" + agent + "' is not one of the spec's agents");
    }
  }
}

struct MazeAxis {
  std::string rooms_label;  // "3x4", or the map's stem
  std::string room_size_label;
  nlohmann::json identity;
  nlohmann::json execution;
};

std::vector<MazeAxis> maze_axis(const SweepSpec& spec, eval::Suite suite) {
  std::vector<MazeAxis> out;
  if (suite == eval::Suite::Aliasing || suite == eval::Suite::Detour) {
    const std::vector<std::string> paths = spec.map.empty() ? eval::default_maps(suite) : std::vector<std::string>{spec.map};
    for (const std::string& path : paths) {
      require_file(path, "map");
      MazeAxis axis;
      axis.rooms_label = std::filesystem::path(path).stem().string();
      axis.identity = {{"map_sha256", sha256_file_hex(path)}};
      axis.execution = {{"map", absolute(path)}};
      out.push_back(std::move(axis));
    }
    return out;
  }
  for (const auto& layout : spec.rooms) {
    for (const int size : spec.room_sizes) {
      env::MazeConfig config;
      env::parse_room_layout(layout, config.rooms_rows, config.rooms_cols);
      config.room_tiles = size;
      config.validate();
      MazeAxis axis;
      axis.rooms_label = config.label();
      axis.room_size_label = std::to_string(size);
      axis.identity = {{"rooms", config.label()}, {"room_size", size}};
      axis.execution = axis.identity;
      out.push_back(std::move(axis));
    }
  }
  return out;
}

// The perturbation axis: each text with its spec; one clean entry without a label when the spec
// has no axis.
std::vector<std::pair<std::string, perturb::PerturbSpec>> perturb_axis(const SweepSpec& spec) {
  if (spec.perturb.empty()) return {{"", perturb::PerturbSpec{}}};
  std::vector<std::pair<std::string, perturb::PerturbSpec>> out;
  for (const auto& text : spec.perturb) out.emplace_back(text, perturb::parse_perturb_spec(text, "perturb"));
  return out;
}

// Every point of the grid, keys in sorted order, as key -> value objects.
std::vector<nlohmann::json> grid_points(const std::map<std::string, std::vector<nlohmann::json>>& grid) {
  std::vector<nlohmann::json> points = {nlohmann::json::object()};
  for (const auto& [key, values] : grid) {
    std::vector<nlohmann::json> next;
    for (const auto& point : points) {
      for (const auto& value : values) {
        nlohmann::json p = point;
        p[key] = value;
        next.push_back(std::move(p));
      }
    }
    points = std::move(next);
  }
  return points;
}

// The overrides of `point` that reach `agent`, scope prefixes removed.
nlohmann::json overrides_for(const std::string& agent, const nlohmann::json& point) {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& item : point.items()) {
    const auto [scope, key] = split_scope(item.key());
    if (scope.empty() || scope == agent) out[key] = item.value();
  }
  return out;
}

bool applies_to(const std::string& agent, const std::string& key) {
  const auto scope = split_scope(key).first;
  return scope.empty() || scope == agent;
}

}  // namespace

namespace {

void read_checkpoints(const nlohmann::json& object, ConfigReader& reader, SweepSpec& spec) {
  const auto& c = object.at("checkpoints");
  if (!c.is_object() || c.empty()) throw ConfigError(reader.path("checkpoints") + ": expected an object of NAME: {\"ego\": FILE, \"allo\": FILE}");
  ConfigReader all = reader.child("checkpoints");
  for (const auto& item : c.items()) {
    ConfigReader one = all.child(item.key().c_str());
    CheckpointPair pair;
    one.read("ego", pair.ego);
    one.read("allo", pair.allo);
    one.finish();
    require_config(!pair.ego.empty() && !pair.allo.empty(), one.where(), "needs both \"ego\" and \"allo\"");
    require_file(pair.ego, one.path("ego"));
    require_file(pair.allo, one.path("allo"));
    spec.checkpoints[item.key()] = pair;
  }
}

void read_variants(const nlohmann::json& object, ConfigReader& reader, SweepSpec& spec) {
  const auto& v = object.at("variants");
  if (!v.is_object() || v.empty()) throw ConfigError(reader.path("variants") + ": expected a non-empty object of NAME: {KEY: VALUE, ...}");
  reader.child("variants");
  for (const auto& item : v.items()) {
    if (!item.value().is_object()) throw ConfigError(reader.path("variants") + "." + item.key() + ": expected an object of option overrides");
    spec.variants[item.key()] = item.value();
  }
}

void read_grid(const nlohmann::json& object, ConfigReader& reader, SweepSpec& spec) {
  const auto& g = object.at("grid");
  if (!g.is_object() || g.empty()) throw ConfigError(reader.path("grid") + ": expected a non-empty object of KEY: [VALUES]");
  reader.child("grid");
  for (const auto& item : g.items()) {
    if (!item.value().is_array() || item.value().empty()) {
      throw ConfigError(reader.path("grid") + "." + item.key() + ": expected a non-empty list of values");
    }
    std::set<std::string> seen;
    for (const auto& value : item.value()) {
      if (!seen.insert(value.dump()).second) throw ConfigError(reader.path("grid") + "." + item.key() + ": the value " + value.dump() + " is listed twice");
    }
    spec.grid[item.key()] = item.value().get<std::vector<nlohmann::json>>();
  }
}

TrainSpec read_train(ConfigReader& reader) {
  ConfigReader t = reader.child("train");
  TrainSpec train;
  t.read("trainer", train.trainer);
  t.read("methods", train.methods);
  std::vector<int> seeds;
  t.read("seeds", seeds);
  if (t.has("seeds")) {
    require_config(!seeds.empty(), t.path("seeds"), "name at least one seed");
    train.seeds.clear();
    for (const int seed : seeds) {
      require_config(seed >= 0, t.path("seeds"), "seeds are >= 0");
      train.seeds.push_back(static_cast<std::uint64_t>(seed));
    }
  }
  t.read("updates", train.updates);
  if (t.has("configs")) {
    ConfigReader configs = t.child("configs");
    std::vector<std::string> names;
    for (const auto& item : configs.value().items()) names.push_back(item.key());
    for (const auto& name : names) {
      std::string path;
      configs.read(name.c_str(), path);
      require_file(path, configs.path(name.c_str()));
      train.configs[name] = path;
    }
    configs.finish();
  }
  t.finish();
  require_config(train.trainer == "rl", t.path("trainer"), "the one trainer a sweep runs is \"rl\" (haif train rl)");
  require_config(!train.methods.empty(), t.path("methods"), "name at least one method");
  require_config(train.updates >= 0, t.path("updates"), "must be >= 0 (0: each config's own)");
  std::set<std::string> seen;
  for (const auto& method : train.methods) {
    if (!seen.insert(method).second) throw ConfigError(t.path("methods") + ": '" + method + "' is named twice");
  }
  std::set<std::uint64_t> seen_seeds;
  for (const auto seed : train.seeds) {
    if (!seen_seeds.insert(seed).second) throw ConfigError(t.path("seeds") + ": " + std::to_string(seed) + " is named twice");
  }
  return train;
}

// What the spec's values must satisfy together, once every key is read.
void check_spec(const SweepSpec& spec, const ConfigReader& reader, const std::string& where) {
  require_config(!spec.agents.empty(), reader.path("agents"), "name at least one agent");
  require_config(!spec.suites.empty(), reader.path("suites"), "name at least one suite");
  require_config(!spec.rooms.empty(), reader.path("rooms"), "name at least one room layout");
  require_config(!spec.room_sizes.empty(), reader.path("room_sizes"), "name at least one room size");
  require_config(!spec.seeds.empty(), reader.path("seeds"), "required, e.g. \"100000:100050\"");
  require_config(spec.record_steps >= 0, reader.path("record_steps"), "must be >= 0");
  for (const auto* list : {&spec.suites, &spec.agents, &spec.rooms}) {
    std::set<std::string> seen;
    for (const auto& item : *list) {
      if (!seen.insert(item).second) throw ConfigError(where + ": '" + item + "' is named twice");
    }
  }
  std::vector<std::pair<std::string, std::string>> perturbations;  // canonical text -> as written
  for (const auto& text : spec.perturb) {
    const std::string canonical = perturb::parse_perturb_spec(text, reader.path("perturb")).canonical();
    for (const auto& [other_canonical, other] : perturbations) {
      if (other_canonical == canonical) throw ConfigError(reader.path("perturb") + ": '" + other + "' and '" + text + "' are the same perturbation");
    }
    perturbations.emplace_back(canonical, text);
  }
  for (const auto& suite : spec.suites) {
    try {
      eval::parse_suite(suite);
    } catch (const Error& e) {
      throw ConfigError(reader.path("suites") + ": " + e.what());
    }
  }
  try {
    eval::parse_seed_range(spec.seeds);
  } catch (const Error& e) {
    throw ConfigError(reader.path("seeds") + ": " + e.what());
  }
  if (!spec.agent_config.empty()) require_file(spec.agent_config, reader.path("agent_config"));
  if (!spec.map.empty()) require_file(spec.map, reader.path("map"));
  const std::set<std::string> agents(spec.agents.begin(), spec.agents.end());
  for (const auto& [name, overrides] : spec.variants) check_override_keys(overrides, reader.path("variants") + "." + name, agents);
  nlohmann::json grid_keys = nlohmann::json::object();
  for (const auto& [key, values] : spec.grid) grid_keys[key] = true;
  check_override_keys(grid_keys, reader.path("grid"), agents);
}

}  // namespace

SweepSpec SweepSpec::from_json(const nlohmann::json& object, const std::string& where) {
  if (!object.is_object()) throw ConfigError(where + ": a sweep spec is a JSON object");
  SweepSpec spec;
  ConfigReader reader(object, where);
  if (reader.has("train")) {
    // A training sweep has no evaluation axes: a key beside "train" is a mistake.
    for (const auto& item : object.items()) {
      if (item.key() != "train") throw ConfigError(where + "." + item.key() + ": a training sweep takes \"train\" alone (evaluate its weights in a sweep of their own)");
    }
    spec.train = read_train(reader);
    return spec;
  }
  reader.read("suites", spec.suites);
  reader.read("agents", spec.agents);
  reader.read("rooms", spec.rooms);
  reader.read("room_sizes", spec.room_sizes);
  reader.read("seeds", spec.seeds);
  reader.read("map", spec.map);
  reader.read("perturb", spec.perturb);
  require_config(!reader.has("perturb") || !spec.perturb.empty(), reader.path("perturb"), "name at least one perturbation (\"none\" for clean views)");
  reader.read("agent_config", spec.agent_config);
  reader.read("record_steps", spec.record_steps);
  if (reader.has("checkpoints")) read_checkpoints(object, reader, spec);
  if (reader.has("variants")) read_variants(object, reader, spec);
  if (reader.has("grid")) read_grid(object, reader, spec);
  reader.finish();
  check_spec(spec, reader, where);
  return spec;
}

SweepSpec load_spec(const std::string& path) { return SweepSpec::from_json(load_json_file(path), path); }

std::vector<std::string> label_columns(const SweepSpec& spec) {
  if (spec.train) return {"method", "seed"};
  std::vector<std::string> columns = {"suite", "agent", "rooms", "room_size"};
  if (!spec.perturb.empty()) columns.push_back("perturb");
  if (!spec.checkpoints.empty()) columns.push_back("checkpoint");
  if (!spec.variants.empty()) columns.push_back("variant");
  for (const auto& [key, values] : spec.grid) columns.push_back(key);
  return columns;
}

bool is_training_run(const Run& run) { return run.execution.value("task", "") == "train"; }

namespace {

std::vector<Run> expand_training(const TrainSpec& train, const AgentResolver& resolver) {
  if (!resolver.resolve_training) throw ConfigError("train: this haif was built without the RL trainer (LibTorch)");
  std::vector<Run> runs;
  for (const auto& method : train.methods) {
    for (const auto seed : train.seeds) {
      const ResolvedAgent resolved = resolver.resolve_training(train, method, seed);
      Run run;
      run.identity = {{"format", kIdentityFormat}, {"task", "train"}, {"trainer", train.trainer}, {"method", method},
                      {"seed", seed}, {"options", resolved.identity}};
      run.id = sha256_hex(run.identity.dump()).substr(0, 12);
      run.execution = {{"task", "train"}, {"trainer", train.trainer}, {"method", method}, {"seed", seed}, {"options", resolved.options}};
      run.labels = {{"method", method}, {"seed", std::to_string(seed)}};
      runs.push_back(std::move(run));
    }
  }
  return runs;
}

// Where in the spec's axes one run stands.
struct RunPoint {
  const std::string& suite_name;
  const std::string& agent;
  const MazeAxis& maze;
  const std::string& perturb_label;
  const perturb::PerturbSpec& perturbation;
  const std::string& checkpoint_name;
  const std::string& variant_name;
  const nlohmann::json& variant;
  const nlohmann::json& point;
};

// Resolving an agent loads its checkpoints; points that share settings share the result.
const ResolvedAgent& resolved_once(const AgentResolver& resolver, std::map<std::string, ResolvedAgent>& cache, const std::string& agent,
                                   const std::string& checkpoint_name, const AgentSettings& settings) {
  const std::string cache_key = agent + "\n" + checkpoint_name + "\n" + settings.overrides.dump();
  auto cached = cache.find(cache_key);
  if (cached == cache.end()) {
    try {
      cached = cache.emplace(cache_key, resolver.resolve(agent, settings)).first;
    } catch (const ConfigError& e) {
      throw ConfigError(std::string(e.what()) + " (a key for one agent only is written AGENT:KEY)");
    }
  }
  return cached->second;
}

Run make_run(const SweepSpec& spec, const RunPoint& at, const ResolvedAgent& resolved) {
  Run run;
  run.identity = {{"format", kIdentityFormat}, {"suite", at.suite_name}, {"agent", at.agent}, {"maze", at.maze.identity},
                  {"seeds", spec.seeds}, {"options", resolved.identity}};
  run.execution = {{"suite", at.suite_name}, {"agent", at.agent}, {"maze", at.maze.execution}, {"seeds", spec.seeds},
                   {"options", resolved.options}, {"record_steps", spec.record_steps}};
  // Only a perturbed run names it, so that a clean run keeps the id it had before the axis.
  if (at.perturbation.active()) {
    run.identity["perturb"] = at.perturbation.canonical();
    run.execution["perturb"] = at.perturbation.canonical();
  }
  run.id = sha256_hex(run.identity.dump()).substr(0, 12);
  run.labels = {{"suite", at.suite_name}, {"agent", at.agent}, {"rooms", at.maze.rooms_label}, {"room_size", at.maze.room_size_label}};
  if (!spec.perturb.empty()) run.labels.emplace_back("perturb", at.perturb_label);
  if (!spec.checkpoints.empty()) run.labels.emplace_back("checkpoint", at.checkpoint_name);
  if (!spec.variants.empty()) {
    // A variant that overrides only other agents' options is, for this one, no variant.
    const bool names_this_agent = at.variant.empty() || !overrides_for(at.agent, at.variant).empty();
    run.labels.emplace_back("variant", names_this_agent ? at.variant_name : "");
  }
  for (const auto& [key, values] : spec.grid) {
    run.labels.emplace_back(key, applies_to(at.agent, key) ? label_of(at.point[key]) : "");
  }
  return run;
}

}  // namespace

std::vector<Run> expand(const SweepSpec& spec, const AgentResolver& resolver) {
  if (spec.train) return expand_training(*spec.train, resolver);
  for (const auto& agent : spec.agents) resolver.check_name(agent);
  bool any_model_agent = false;
  for (const auto& agent : spec.agents) any_model_agent = any_model_agent || resolver.uses_models(agent);
  if (!any_model_agent && !spec.checkpoints.empty()) throw ConfigError("checkpoints: no agent of the spec runs the learned models");
  if (!any_model_agent && !spec.agent_config.empty()) throw ConfigError("agent_config: no agent of the spec takes an agent config");

  std::map<std::string, nlohmann::json> variants = spec.variants;
  if (variants.empty()) variants[""] = nlohmann::json::object();
  const std::vector<nlohmann::json> points = grid_points(spec.grid);
  const auto perturbations = perturb_axis(spec);

  std::vector<Run> runs;
  std::set<std::string> ids;
  std::map<std::string, ResolvedAgent> resolved_cache;
  for (const auto& suite_name : spec.suites) {
    const eval::Suite suite = eval::parse_suite(suite_name);
    const std::vector<MazeAxis> mazes = maze_axis(spec, suite);
    for (const auto& agent : spec.agents) {
      const bool models = resolver.uses_models(agent);
      std::vector<std::pair<std::string, const CheckpointPair*>> checkpoint_axis;
      if (models && !spec.checkpoints.empty()) {
        for (const auto& [name, pair] : spec.checkpoints) checkpoint_axis.emplace_back(name, &pair);
      } else {
        checkpoint_axis.emplace_back("", nullptr);
      }
      // Mazes, each under every perturbation: one axis of worlds.
      std::vector<std::pair<const MazeAxis*, const std::pair<std::string, perturb::PerturbSpec>*>> worlds;
      for (const auto& maze : mazes)
        for (const auto& perturbation : perturbations) worlds.emplace_back(&maze, &perturbation);
      for (const auto& [maze_pointer, perturbation_pointer] : worlds) {
        const MazeAxis& maze = *maze_pointer;
        const auto& [perturb_label, perturbation] = *perturbation_pointer;
        for (const auto& [checkpoint_name, checkpoint] : checkpoint_axis) {
          for (const auto& [variant_name, variant] : variants) {
            for (const auto& point : points) {
              const RunPoint at{suite_name, agent, maze, perturb_label, perturbation, checkpoint_name, variant_name, variant, point};
              nlohmann::json merged = overrides_for(agent, variant);
              const nlohmann::json from_grid = overrides_for(agent, point);
              for (const auto& item : from_grid.items()) merged[item.key()] = item.value();
              AgentSettings settings;
              settings.checkpoints = checkpoint;
              settings.agent_config = models ? spec.agent_config : "";
              settings.overrides = merged;
              const Run run = make_run(spec, at, resolved_once(resolver, resolved_cache, agent, checkpoint_name, settings));
              // Points that resolve to one run (a key scoped to another agent, a variant equal to
              // the defaults) run once, under the first point's names.
              if (!ids.insert(run.id).second) continue;
              runs.push_back(run);
            }
          }
        }
      }
    }
  }
  return runs;
}

nlohmann::json run_to_json(const Run& run) {
  nlohmann::json labels = nlohmann::json::array();
  for (const auto& [column, value] : run.labels) labels.push_back({column, value});
  return {{"id", run.id}, {"labels", labels}, {"identity", run.identity}, {"execution", run.execution}};
}

Run run_from_json(const nlohmann::json& object, const std::string& where) {
  Run run;
  try {
    run.id = object.at("id").get<std::string>();
    run.identity = object.at("identity");
    run.execution = object.at("execution");
    for (const auto& pair : object.at("labels")) run.labels.emplace_back(pair.at(0).get<std::string>(), pair.at(1).get<std::string>());
  } catch (const nlohmann::json::exception&) {
    throw FormatError(where + ": not a run record of haif sweep");
  }
  if (run.id.size() != 12) throw FormatError(where + ": bad run id");
  return run;
}

}  // namespace haif::sweep
