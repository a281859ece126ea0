#pragma once
// Records an episode in the reference fixtures' format (FORMAT.md of shared/fixtures/reference_env):
// NAME.json (config, grid after reset, per-step state), NAME.frames.png (the views stacked) and
// NAME.final_full.png. A recorded episode can be replayed by the fixture tests, so a hand-driven
// or scripted episode becomes a regression case.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "haif/core/image.hpp"
#include "haif/env/environment.hpp"

namespace haif::env {

class EpisodeRecorder {
 public:
  // Starts from the environment's current (freshly reset) state.
  explicit EpisodeRecorder(const Environment& environment);
  // Call after each env.step(action).
  void record(const Environment& environment, Action action);

  std::size_t steps() const { return steps_.size() - 1; }
  nlohmann::json to_json() const;
  // Writes the three files atomically into `directory`.
  void write(const Environment& environment, const std::string& directory, const std::string& name) const;

 private:
  nlohmann::json header_;
  std::vector<nlohmann::json> steps_;
  std::vector<ImageRGB> frames_;
};

}  // namespace haif::env
