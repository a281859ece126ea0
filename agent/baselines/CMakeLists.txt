add_library(haif_baselines
  src/local_map.cpp
  src/map_agent.cpp
  src/frontier.cpp
  src/walkers.cpp
  src/count.cpp
  src/pose_graph.cpp
  src/oracle_planner.cpp
  src/oracle.cpp
  src/room_tour.cpp
  src/factory.cpp
)
target_include_directories(haif_baselines PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(haif_baselines PUBLIC haif_agent_interface haif_cogmap haif_env haif_core)
haif_target_defaults(haif_baselines)
