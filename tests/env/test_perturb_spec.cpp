// The perturbation spec text: levels and their documented parameters, keys and ranges, one-line
// errors that name the key, the canonical text and tag that identify a spec.
#include <catch2/catch.hpp>

#include <sstream>
#include <string>

#include "haif/core/error.hpp"
#include "haif/perturb/perturb_spec.hpp"

using namespace haif;
using namespace haif::perturb;

namespace {

std::string perturb_error_of(const std::string& text) {
  try {
    parse_perturb_spec(text, "--perturb");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("the named levels have their documented parameters", "[env][perturb]") {
  CHECK(level("mild").canonical() == "noise=8,brightness=0.15,contrast=0.1,hue=10,drop=0.02,slip=0.01,heading_bias=0.05");

  const PerturbSpec moderate = level("moderate");
  // The floor for moderate, all at once.
  CHECK(moderate.view.noise >= 16);
  CHECK(moderate.view.brightness >= 0.3);
  CHECK(moderate.view.hue >= 20);
  CHECK(moderate.view.drop >= 0.05);
  CHECK(moderate.canonical() ==
        "noise=16,brightness=0.3,contrast=0.2,hue=20,blur=0.5,patches=1,patch_size=8,drop=0.05,slip=0.02,heading_bias=0.1");

  const PerturbSpec severe = level("severe");
  CHECK(severe.canonical() ==
        "noise=32,brightness=0.5,contrast=0.4,hue=45,blur=1,patches=2,patch_size=12,drop=0.15,slip=0.05,heading_bias=0.2");
  CHECK_FALSE(level("none").active());
  CHECK(level_names() == std::vector<std::string>{"none", "mild", "moderate", "severe"});
}

TEST_CASE("a level, its views and drift parts and keys parse left to right", "[env][perturb]") {
  CHECK(parse_perturb_spec("moderate", "x") == level("moderate"));
  CHECK_FALSE(parse_perturb_spec("none", "x").active());

  const PerturbSpec views = parse_perturb_spec("views=severe", "x");
  CHECK(views.view == level("severe").view);
  CHECK_FALSE(views.drift.active());
  const PerturbSpec drift = parse_perturb_spec("drift=mild", "x");
  CHECK_FALSE(drift.view.active());
  CHECK(drift.drift == level("mild").drift);
  const PerturbSpec mixed = parse_perturb_spec("moderate, drift=none, noise=4", "x");
  CHECK(mixed.view.noise == 4);
  CHECK(mixed.view.hue == 20);
  CHECK_FALSE(mixed.drift.active());

  const PerturbSpec keys_only = parse_perturb_spec("noise=16,brightness=0.3,hue=20,drop=0.05,slip=0.1,heading_bias=2", "x");
  CHECK(keys_only.view.noise == 16);
  CHECK(keys_only.view.brightness == 0.3);
  CHECK(keys_only.view.hue == 20);
  CHECK(keys_only.view.drop == 0.05);
  CHECK(keys_only.view.contrast == 0);
  CHECK(keys_only.drift.slip == 0.1);
  CHECK(keys_only.drift.heading_bias == 2);
  // Ranges are inclusive.
  CHECK(parse_perturb_spec("noise=64,hue=180,blur=4,patches=8,patch_size=28,drop=1,slip=1,heading_bias=10", "x").view.noise == 64);
}

TEST_CASE("the canonical text reads back as the same spec, and names only active keys", "[env][perturb]") {
  for (const auto& name : level_names()) {
    const PerturbSpec spec = level(name);
    if (!spec.active()) {
      CHECK(spec.canonical().empty());
      continue;
    }
    CHECK(parse_perturb_spec(spec.canonical(), "x") == spec);
  }
  CHECK(parse_perturb_spec("patch_size=20,noise=3", "x").canonical() == "noise=3");  // no patches: no patch size
  CHECK(parse_perturb_spec("patches=2,patch_size=20", "x").canonical() == "patches=2,patch_size=20");
  CHECK(parse_perturb_spec("patches=2,patch_size=20", "x") == parse_perturb_spec("patch_size=20,patches=2", "x"));
}

TEST_CASE("tags name the level and hash the parameters", "[env][perturb]") {
  CHECK(PerturbSpec{}.tag().empty());
  const std::string moderate = level("moderate").tag();
  CHECK(moderate.rfind("moderate-", 0) == 0);
  CHECK(moderate.size() == std::string("moderate-").size() + 8);
  CHECK(parse_perturb_spec("views=moderate", "x").tag().rfind("views-moderate-", 0) == 0);
  CHECK(parse_perturb_spec("drift=severe", "x").tag().rfind("drift-severe-", 0) == 0);
  CHECK(parse_perturb_spec("views=mild,drift=severe", "x").tag().rfind("views-mild+drift-severe-", 0) == 0);
  const std::string custom = parse_perturb_spec("moderate,noise=17", "x").tag();
  CHECK(custom.rfind("custom-", 0) == 0);
  // The same parameters spelled out are the same perturbation.
  CHECK(parse_perturb_spec(level("moderate").canonical(), "x").tag() == moderate);
  CHECK(parse_perturb_spec("noise=17", "x").tag() != parse_perturb_spec("noise=18", "x").tag());
}

TEST_CASE("bad perturbation text is one line naming the key and its range", "[env][perturb]") {
  CHECK(perturb_error_of("noise=80") == "--perturb: noise=80 is outside 0..64 (pixel noise sigma, of 255)");
  CHECK(perturb_error_of("noise=-1") == "--perturb: noise=-1 is outside 0..64 (pixel noise sigma, of 255)");
  CHECK(perturb_error_of("brightness=abc") == "--perturb: brightness=abc: expected a number in 0..0.9 (gain in [1-b, 1+b] per frame)");
  CHECK(perturb_error_of("patches=1.5") == "--perturb: patches=1.5: expected a whole number in 0..8 (occluding squares per frame)");
  CHECK(perturb_error_of("drop=nan") == "--perturb: drop=nan: expected a number in 0..1 (probability of an all-black frame)");
  CHECK(perturb_error_of("hue=") == "--perturb: hue=: expected a number in 0..180 (hue turn in degrees, sign per episode)");
  CHECK(perturb_error_of("nois=3").rfind("--perturb: unknown key 'nois' (keys: noise, brightness, contrast, hue, blur, patches, patch_size, drop, "
                                 "slip, heading_bias, views, drift)", 0) == 0);
  CHECK(perturb_error_of("extreme").rfind("--perturb: 'extreme' is not a level (none, mild, moderate, severe)", 0) == 0);
  CHECK(perturb_error_of("views=loud").rfind("--perturb: 'views=loud' is not a level", 0) == 0);
  CHECK(perturb_error_of("noise=3,noise=4") == "--perturb: 'noise' is named twice");
  CHECK(perturb_error_of("mild,severe") == "--perturb: 'severe': a second level");
  CHECK(perturb_error_of("noise=3,moderate").rfind("--perturb: 'moderate' comes after a KEY=VALUE item", 0) == 0);
  CHECK(perturb_error_of("").rfind("--perturb: empty perturbation", 0) == 0);
  CHECK(perturb_error_of("noise=3,,hue=2").rfind("--perturb: empty item in 'noise=3,,hue=2'", 0) == 0);
  for (const std::string bad : {"noise=80", "nois=3", "extreme", "", "patches=1.5"}) CHECK(perturb_error_of(bad).find('\n') == std::string::npos);
}

TEST_CASE("every key takes its range's ends and refuses a value past them, by name", "[env][perturb]") {
  REQUIRE(keys().size() == 10);
  for (const auto& key : keys()) {
    INFO(key.name);
    const std::string name = key.name;
    std::ostringstream low, high, past;
    low << key.min;
    high << key.max;
    past << key.max + 1;
    CHECK_NOTHROW(parse_perturb_spec(name + "=" + low.str(), "x"));
    CHECK_NOTHROW(parse_perturb_spec(name + "=" + high.str(), "x"));
    const std::string message = perturb_error_of(name + "=" + past.str());
    CHECK(message.find(name + "=" + past.str() + " is outside " + low.str() + ".." + high.str()) != std::string::npos);
  }
}
