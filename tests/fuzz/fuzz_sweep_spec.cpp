// A sweep spec (haif sweep run SPEC.json) and a run record (runs/ID/run.json, what a Slurm task
// reads back); the first byte picks which.
#include <nlohmann/json.hpp>

#include "fuzz_support.hpp"
#include "haif/core/config.hpp"
#include "haif/sweep/spec.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const bool run_record = data[0] & 1;
  return haif::fuzz::run_reader("sweep spec", [&] {
    const nlohmann::json document = haif::parse_json_text(haif::fuzz::text_of(data + 1, size - 1), "fuzz.json");
    if (run_record) {
      haif::sweep::run_from_json(document, "run.json");
    } else {
      haif::sweep::SweepSpec::from_json(document, "spec.json");
    }
  });
}
