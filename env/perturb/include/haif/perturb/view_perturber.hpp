#pragma once
// The RGB perturbations of one episode. Frame k's pixels depend only on (episode seed, k) and the
// clean pixels, never on what ran before or beside it: the same seed gives the same bytes, on
// any thread count, however many frames were perturbed before.
#include <cstdint>

#include "haif/perturb/perturb_spec.hpp"

namespace haif::perturb {

class ViewPerturber {
 public:
  ViewPerturber(const ViewPerturbation& parameters, std::uint64_t episode_seed);

  bool active() const { return parameters_.active(); }
  // Perturbs a 56x56x3 view in place as frame `frame` of the episode (0 = after reset).
  void apply(std::uint64_t frame, std::uint8_t* rgb) const;
  // Whether frame `frame` is dropped (all black), as apply() decides it.
  bool dropped(std::uint64_t frame) const;
  // This episode's hue turn in degrees: +hue or -hue.
  double hue_turn() const { return hue_turn_; }

 private:
  ViewPerturbation parameters_;
  std::uint64_t frame_seed_;
  double hue_turn_ = 0.0;
};

}  // namespace haif::perturb
