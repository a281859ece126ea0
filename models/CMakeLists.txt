# LibTorch models: Gaussians, the egocentric model, checkpoints and the agent-facing imagination API.

add_library(haif_models
  src/ego_config.cpp
  src/gaussian.cpp
  src/egocentric_model.cpp
  src/ego_reference_codec.cpp
  src/ego_tile_codec.cpp
  src/checkpoint.cpp
  src/torch_archive.cpp
  src/ego_imagination.cpp
  src/allo_config.cpp
  src/allocentric_model.cpp
  src/place_model.cpp
  src/reference_gqn.cpp
  src/threads.cpp
  src/view_reader.cpp
)
target_include_directories(haif_models PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(haif_models PUBLIC haif_env "${TORCH_LIBRARIES}")
# The precompiled LibTorch header of every LibTorch target (haif_torch_pch).
target_precompile_headers(haif_models PRIVATE src/torch_pch.hpp)
haif_target_defaults(haif_models)
