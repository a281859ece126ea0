add_library(haif_env
  src/types.cpp
  src/grid.cpp
  src/maze_config.cpp
  src/maze_generator.cpp
  src/maze_structure.cpp
  src/view.cpp
  src/rasterise.cpp
  src/render.cpp
  src/environment.cpp
  src/coverage.cpp
  src/grid_search.cpp
  src/map_file.cpp
  src/episode_record.cpp
)
target_include_directories(haif_env PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(haif_env PUBLIC haif_core)
haif_target_defaults(haif_env)
add_subdirectory(perturb)
add_subdirectory(vector)
