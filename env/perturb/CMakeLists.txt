# Perturbed observations and odometry drift (docs/ROBUSTNESS.md): what the agent gets of an
# environment, changed deterministically per episode seed. No LibTorch; only haif_env below it.
add_library(haif_perturb
  src/perturb_spec.cpp
  src/perturb_levels.cpp
  src/pixel_ops.cpp
  src/view_perturber.cpp
  src/odometry_drift.cpp
  src/perturbed_observations.cpp
)
target_include_directories(haif_perturb PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(haif_perturb PUBLIC haif_env haif_core)
haif_target_defaults(haif_perturb)
