// A saved cognitive map (haif map build --out M.json, haif map render M.json): whatever loads must
// save again to the same document.
#include <nlohmann/json.hpp>

#include "fuzz_support.hpp"
#include "haif/core/config.hpp"
#include "haif/cogmap/cognitive_map.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return haif::fuzz::run_reader("cognitive map", [&] {
    const nlohmann::json document = haif::parse_json_text(haif::fuzz::text_of(data, size), "fuzz.json");
    const haif::cogmap::CognitiveMap map = haif::cogmap::CognitiveMap::from_json(document, "fuzz.json");
    const nlohmann::json saved = map.to_json();
    if (haif::cogmap::CognitiveMap::from_json(saved, "again.json").to_json() != saved) std::abort();
  });
}
