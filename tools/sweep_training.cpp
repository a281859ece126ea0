#include "sweep_training.hpp"

namespace haif::tools {

SweepTrainer& sweep_trainer() {
  static SweepTrainer trainer;
  return trainer;
}

}  // namespace haif::tools
