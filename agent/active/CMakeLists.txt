# The haif agent: egocentric and allocentric models, the cognitive map and expected free energy
# over L-shaped policies. Needs the LibTorch layer (haif_models); the agent's public headers stay
# torch-free.
add_library(haif_active
  src/agent_config.cpp
  src/tile_reader.cpp
  src/policies.cpp
  src/free_energy.cpp
  src/frontier.cpp
  src/predicted_floor.cpp
  src/candidates.cpp
  src/policy_planner.cpp
  src/commitment.cpp
  src/place_routing.cpp
  src/allocentric_terms.cpp
  src/places.cpp
  src/rooms.cpp
  src/predicted_rooms.cpp
  src/world/floor_colours.cpp
  src/world/goal_sighting.cpp
  src/world/tile_world.cpp
  src/world/predicted_world.cpp
  src/world/world.cpp
  src/map_memory.cpp
  src/goal_follower.cpp
  src/relocation/hypotheses.cpp
  src/relocation/map_matcher.cpp
  src/relocation/relocation.cpp
  src/relocation/map_relocation.cpp
  src/relocation/place_model_relocation.cpp
  src/step_record.cpp
  src/active_agent.cpp
  src/register.cpp
)
target_include_directories(haif_active PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(haif_active PUBLIC haif_agent_interface haif_env haif_core
  PRIVATE haif_models haif_baselines haif_cogmap)
# On the one file that reads it: an absolute path in every file's flags would keep ccache from
# serving another clone (CMakeLists.txt, "ccache"); the file compiles outside the unity batches.
set_source_files_properties(src/register.cpp PROPERTIES COMPILE_DEFINITIONS "HAIF_WEIGHTS_DIR=\"${PROJECT_SOURCE_DIR}/weights\"")
haif_target_defaults(haif_active)
