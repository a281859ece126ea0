// The spec text of a perturbation: parsing (strict, one-line errors naming the key and its
// range), the canonical text and the short tag that identify a spec.
#include "haif/perturb/perturb_spec.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <set>

#include "haif/core/error.hpp"
#include "haif/core/hash.hpp"
#include "haif/core/rng.hpp"

namespace haif::perturb {
namespace {

// One parameter of a spec, as a reference into it: exactly one of the two is set.
struct Slot {
  double* real = nullptr;
  int* whole = nullptr;
};

// By the index of the key in keys().
Slot slot(PerturbSpec& s, std::size_t index) {
  switch (index) {
    case 0: return {&s.view.noise, nullptr};
    case 1: return {&s.view.brightness, nullptr};
    case 2: return {&s.view.contrast, nullptr};
    case 3: return {&s.view.hue, nullptr};
    case 4: return {&s.view.blur, nullptr};
    case 5: return {nullptr, &s.view.patches};
    case 6: return {nullptr, &s.view.patch_size};
    case 7: return {&s.view.drop, nullptr};
    case 8: return {&s.drift.slip, nullptr};
    case 9: return {&s.drift.heading_bias, nullptr};
  }
  throw Error("perturbation: no key with index " + std::to_string(index));
}

// Shortest text that reads back as the same double: "0.3", not "0.29999999999999999".
std::string number_text(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

std::string trimmed(const std::string& text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string::npos) return "";
  return text.substr(first, text.find_last_not_of(" \t") - first + 1);
}

std::string range_text(const KeyInfo& key) {
  return number_text(key.min) + ".." + number_text(key.max) + " (" + key.meaning + ")";
}

std::string known_keys() {
  std::string list;
  for (const auto& key : keys()) list += std::string(list.empty() ? "" : ", ") + key.name;
  return list + ", views, drift";
}

double parse_value(const KeyInfo& key, const std::string& text, const std::string& where) {
  const std::string item = std::string(key.name) + "=" + text;
  const char* begin = text.c_str();
  char* end = nullptr;
  const double value = text.empty() ? 0.0 : std::strtod(begin, &end);
  if (text.empty() || end != begin + text.size() || !std::isfinite(value) || (key.integer && value != std::floor(value))) {
    throw ConfigError(where + ": " + item + ": expected " + (key.integer ? "a whole number" : "a number") + " in " + range_text(key));
  }
  if (value < key.min || value > key.max) throw ConfigError(where + ": " + item + " is outside " + range_text(key));
  return value;
}

PerturbSpec level_for(const std::string& name, const std::string& item, const std::string& where) {
  try {
    return level(name);
  } catch (const ConfigError&) {
    throw ConfigError(where + ": '" + item + "' is not a level (none, mild, moderate, severe) or a KEY=VALUE item (keys: " + known_keys() + ")");
  }
}

// The name part of a tag: which levels the two parts are, if they are levels.
std::string level_part(const PerturbSpec& spec) {
  std::string view_level, drift_level;
  for (const auto& name : level_names()) {
    const PerturbSpec l = level(name);
    if (view_level.empty() && l.view == spec.view) view_level = name;
    if (drift_level.empty() && l.drift == spec.drift) drift_level = name;
  }
  if (view_level.empty() || drift_level.empty()) return "custom";
  if (view_level == drift_level) return view_level;
  if (drift_level == "none") return "views-" + view_level;
  if (view_level == "none") return "drift-" + drift_level;
  return "views-" + view_level + "+drift-" + drift_level;
}

}  // namespace

bool ViewPerturbation::operator==(const ViewPerturbation& o) const {
  // patch_size means nothing without patches: two specs that differ only there are one.
  return noise == o.noise && brightness == o.brightness && contrast == o.contrast && hue == o.hue && blur == o.blur &&
         patches == o.patches && (patches == 0 || patch_size == o.patch_size) && drop == o.drop;
}

const std::vector<KeyInfo>& keys() {
  static const std::vector<KeyInfo> table = {
      {"noise", 0, 64, false, "pixel noise sigma, of 255"},
      {"brightness", 0, 0.9, false, "gain in [1-b, 1+b] per frame"},
      {"contrast", 0, 0.9, false, "contrast factor in [1-c, 1+c] per frame"},
      {"hue", 0, 180, false, "hue turn in degrees, sign per episode"},
      {"blur", 0, 4, false, "Gaussian blur sigma in pixels"},
      {"patches", 0, 8, true, "occluding squares per frame"},
      {"patch_size", 2, 28, true, "side of a square in pixels"},
      {"drop", 0, 1, false, "probability of an all-black frame"},
      {"slip", 0, 1, false, "probability that a step's motion is not reported"},
      {"heading_bias", 0, 10, false, "heading drift in degrees per step"},
  };
  return table;
}

std::string PerturbSpec::canonical() const {
  PerturbSpec copy = *this;
  std::string text;
  for (std::size_t i = 0; i < keys().size(); ++i) {
    const Slot s = slot(copy, i);
    const double value = s.real != nullptr ? *s.real : static_cast<double>(*s.whole);
    const bool is_patch_size = std::string(keys()[i].name) == "patch_size";
    if (is_patch_size ? view.patches == 0 : value == 0.0) continue;
    text += std::string(text.empty() ? "" : ",") + keys()[i].name + "=" + number_text(value);
  }
  return text;
}

std::string PerturbSpec::tag() const {
  if (!active()) return "";
  return level_part(*this) + "-" + sha256_hex(canonical()).substr(0, 8);
}

PerturbSpec parse_perturb_spec(const std::string& text, const std::string& where) {
  const std::string expected = "expected a level (none, mild, moderate, severe) or KEY=VALUE items separated by commas";
  if (trimmed(text).empty()) throw ConfigError(where + ": empty perturbation (" + expected + ")");
  PerturbSpec spec;
  std::set<std::string> named;  // keys and level kinds seen
  bool keys_started = false;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = text.find(',', start);
    const std::string item = trimmed(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (item.empty()) throw ConfigError(where + ": empty item in '" + text + "' (" + expected + ")");
    const std::size_t eq = item.find('=');
    const std::string key = eq == std::string::npos ? "" : trimmed(item.substr(0, eq));
    const std::string value = eq == std::string::npos ? "" : trimmed(item.substr(eq + 1));
    if (eq == std::string::npos || key == "views" || key == "drift") {
      const std::string kind = eq == std::string::npos ? "level" : key;
      if (keys_started) throw ConfigError(where + ": '" + item + "' comes after a KEY=VALUE item; name levels first, then the keys that refine them");
      if (!named.insert(kind).second) throw ConfigError(where + ": '" + item + "': " + (kind == "level" ? "a second level" : kind + "= is named twice"));
      const PerturbSpec l = level_for(eq == std::string::npos ? item : value, item, where);
      if (kind != "drift") spec.view = l.view;
      if (kind != "views") spec.drift = l.drift;
    } else {
      std::size_t index = 0;
      while (index < keys().size() && key != keys()[index].name) ++index;
      if (index == keys().size()) throw ConfigError(where + ": unknown key '" + key + "' (keys: " + known_keys() + ")");
      if (!named.insert(key).second) throw ConfigError(where + ": '" + key + "' is named twice");
      keys_started = true;
      const double v = parse_value(keys()[index], value, where);
      const Slot s = slot(spec, index);
      if (s.real != nullptr) *s.real = v;
      else *s.whole = static_cast<int>(v);
    }
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return spec;
}

std::uint64_t perturbation_seed(std::uint64_t maze_seed) {
  // A fixed stream id ("perturb" in ASCII), apart from every other stream derived from a maze seed.
  return derive_seed(maze_seed, 0x70657274757262ull);
}

}  // namespace haif::perturb
