// The named perturbation levels, as spec text (docs/ROBUSTNESS.md has the same table). Their
// parameters are part of each perturbed episode's identity (PerturbSpec::tag hashes them), so
// changing one here makes new keys, never mixed results.
#include "haif/core/error.hpp"
#include "haif/perturb/perturb_spec.hpp"

namespace haif::perturb {
namespace {

struct Level {
  const char* name;
  const char* text;
};

// `moderate` holds the floor: σ = 16 noise, ±30 % brightness, a 20° hue shift and 5 %
// dropped frames together; contrast, blur and one tile-sized occluder on top.
const Level kLevels[] = {
    {"mild", "noise=8,brightness=0.15,contrast=0.1,hue=10,drop=0.02,slip=0.01,heading_bias=0.05"},
    {"moderate", "noise=16,brightness=0.3,contrast=0.2,hue=20,blur=0.5,patches=1,patch_size=8,drop=0.05,slip=0.02,heading_bias=0.1"},
    {"severe", "noise=32,brightness=0.5,contrast=0.4,hue=45,blur=1,patches=2,patch_size=12,drop=0.15,slip=0.05,heading_bias=0.2"},
};

}  // namespace

const std::vector<std::string>& level_names() {
  static const std::vector<std::string> names = {"none", "mild", "moderate", "severe"};
  return names;
}

PerturbSpec level(const std::string& name) {
  if (name == "none") return PerturbSpec{};
  for (const Level& l : kLevels) {
    // Key items only, so parsing a level never asks for a level.
    if (name == l.name) return parse_perturb_spec(l.text, std::string("level ") + l.name);
  }
  throw ConfigError("'" + name + "' is not a perturbation level (known: none, mild, moderate, severe)");
}

}  // namespace haif::perturb
