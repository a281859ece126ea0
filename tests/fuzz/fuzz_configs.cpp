// Every strict config reader behind a JSON file a user writes: the first byte picks the section,
// the rest is the document.
#include <nlohmann/json.hpp>

#include "fuzz_support.hpp"
#include "haif/core/config.hpp"
#include "haif/active/agent_config.hpp"
#include "haif/cogmap/config.hpp"
#include "haif/env/maze_config.hpp"
#include "haif/models/allo_config.hpp"
#include "haif/models/ego_config.hpp"
#include "haif/training/collect_config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const int section = data[0] % 6;
  return haif::fuzz::run_reader("configs", [&] {
    const nlohmann::json document = haif::parse_json_text(haif::fuzz::text_of(data + 1, size - 1), "fuzz.json");
    switch (section) {
      case 0: haif::env::MazeConfig::from_json(document).validate(); break;
      case 1: haif::cogmap::CognitiveMapConfig::from_json(document); break;
      case 2: haif::training::CollectConfig::from_json(document); break;
      case 3: haif::models::EgoModelConfig::from_json(document); break;
      case 4: haif::models::AlloModelConfig::from_json(document); break;
      case 5: haif::active::AgentConfig::from_json(document, "agent", haif::active::AgentConfig{}).validate(); break;
    }
  });
}
