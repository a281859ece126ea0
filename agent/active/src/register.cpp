#include <filesystem>

#include "haif/active/active_agent.hpp"
#include "haif/active/haif_agent.hpp"
#include "haif/core/config.hpp"
#include "haif/core/error.hpp"

namespace haif::active {
namespace {

struct Resolved {
  AgentConfig config;
  std::string ego;
  std::string allo;
  std::string view;
};

Resolved resolve(const nlohmann::json& options) {
  Resolved r;
  r.ego = default_ego_checkpoint();
  r.allo = default_allo_checkpoint();
  r.view = default_view_checkpoint();
  ConfigReader reader(options, "agent options");
  reader.read("checkpoint_ego", r.ego);
  reader.read("checkpoint_allo", r.allo);
  reader.read("checkpoint_view", r.view);
  if (reader.has("agent_config")) {
    const nlohmann::json& object = options.at("agent_config");
    const std::string preset = object.is_object() && object.contains("preset") && object["preset"].is_string() ? object["preset"].get<std::string>() : "haif";
    r.config = AgentConfig::from_json(object, "agent", AgentConfig::preset_named(preset));
    reader.child("agent_config");  // consumed; its keys were checked above
  }
  reader.finish();
  for (const std::string* path : {&r.ego, &r.allo}) {
    if (!std::filesystem::is_regular_file(*path)) throw FormatError(*path + ": no such checkpoint file");
  }
  if (r.config.cell_reader == CellReader::Learned && !std::filesystem::is_regular_file(r.view)) {
    throw FormatError(r.view + ": no such checkpoint file (cell_reader \"learned\" reads the view reader's weights)");
  }
  return r;
}

}  // namespace

std::string default_ego_checkpoint() { return std::string(HAIF_WEIGHTS_DIR) + "/ego.pt"; }
std::string default_allo_checkpoint() { return std::string(HAIF_WEIGHTS_DIR) + "/allo.pt"; }
std::string default_view_checkpoint() { return std::string(HAIF_WEIGHTS_DIR) + "/view.pt"; }

void check_agent_options(const nlohmann::json& options) {
  const Resolved r = resolve(options);
  ActiveAgent probe(r.config, r.ego, r.allo, r.view);  // loads the checkpoints: a bad file fails here
}

void add_haif_agent(agent::AgentFactory& factory) {
  factory.add("haif",
              "the hierarchical active-inference agent: egocentric and allocentric models, cognitive map, expected free energy", false,
              [](const agent::AgentContext& context) {
                const Resolved r = resolve(context.options);
                return std::make_unique<ActiveAgent>(r.config, r.ego, r.allo, r.view);
              });
}

}  // namespace haif::active
