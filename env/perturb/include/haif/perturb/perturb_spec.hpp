#pragma once
// What a perturbed episode changes in what the agent gets (docs/ROBUSTNESS.md): its RGB view and
// its odometry. The symbolic view and every ground-truth field stay exact, since metrics read
// them. A spec is written `moderate` or `noise=16,brightness=0.3,...`; its canonical text (every
// active parameter in a fixed order) is what identifies it in episode keys and run ids.
#include <cstdint>
#include <string>
#include <vector>

namespace haif::perturb {

// Applied to every frame the agent sees, in this order: hue, patches, brightness, contrast, blur,
// noise; a dropped frame replaces the result by black. Zero turns a perturbation off.
struct ViewPerturbation {
  double noise = 0.0;       // Gaussian pixel noise σ, of 255, per channel and frame (0..64)
  double brightness = 0.0;  // gain drawn per frame in [1 - b, 1 + b] (0..0.9)
  double contrast = 0.0;    // factor drawn per frame in [1 - c, 1 + c] about the frame's mean grey (0..0.9)
  double hue = 0.0;         // degrees; per episode the hue of every coloured pixel turns by +hue or -hue (0..180)
  double blur = 0.0;        // Gaussian blur σ in pixels (0..4)
  int patches = 0;          // occluding squares per frame, each of one random colour at a random place (0..8)
  int patch_size = 8;       // their side in pixels (2..28); only matters with patches > 0
  double drop = 0.0;        // probability that a frame is all black (0..1)

  bool active() const { return noise > 0 || brightness > 0 || contrast > 0 || hue > 0 || blur > 0 || patches > 0 || drop > 0; }
  bool operator==(const ViewPerturbation& o) const;
};

// The odometry the agent gets (odometry and motion; collision and the commanded action stay
// exact). A step that moved or turned is, with probability `slip`, reported as no motion at all;
// the reported heading also carries a bias that grows by `heading_bias` degrees per step (its
// sign drawn per episode) and turns it by a quarter turn whenever it rounds to one. Forward
// steps are integrated along the reported heading.
struct OdometryDrift {
  double slip = 0.0;          // probability that a step's motion is lost (0..1)
  double heading_bias = 0.0;  // degrees per step (0..10)

  bool active() const { return slip > 0 || heading_bias > 0; }
  bool operator==(const OdometryDrift& o) const { return slip == o.slip && heading_bias == o.heading_bias; }
};

struct PerturbSpec {
  ViewPerturbation view;
  OdometryDrift drift;

  bool active() const { return view.active() || drift.active(); }
  bool operator==(const PerturbSpec& o) const { return view == o.view && drift == o.drift; }
  // "" for none; else `key=value` items joined by commas, the keys in kKeys' order, only the
  // active ones (patch_size with patches). Parsing it gives the same spec back.
  std::string canonical() const;
  // A short name for labels and paths: the level's name (or views-LEVEL, drift-LEVEL,
  // views-L1+drift-L2, custom), a dash and 8 hex digits of the canonical text's SHA-256, so that
  // a level whose parameters change is another perturbation. "" for none.
  std::string tag() const;
};

// The named levels, mildest first, and "none".
const std::vector<std::string>& level_names();
// Throws ConfigError for a name that is not a level.
PerturbSpec level(const std::string& name);

// The keys a spec text takes, in canonical order, with their ranges (for messages and --help).
struct KeyInfo {
  const char* name;
  double min;
  double max;
  bool integer;
  const char* meaning;
};
const std::vector<KeyInfo>& keys();

// Parses `LEVEL`, `views=LEVEL` / `drift=LEVEL` and `KEY=VALUE` items separated by commas, left
// to right: a level sets both parts, views= or drift= one part, a key one parameter. Levels come
// before keys (a key refines them), and a level kind or a key named twice is an error. Throws
// ConfigError "WHERE: ..." naming the bad item, key and range, on one line.
PerturbSpec parse_perturb_spec(const std::string& text, const std::string& where);

// The seed of an episode's perturbations, from its maze seed: the same for every agent and
// every program (harness, haif run, Python), so that they see the same perturbed pixels.
std::uint64_t perturbation_seed(std::uint64_t maze_seed);

}  // namespace haif::perturb
