add_library(haif_eval
  src/suite.cpp
  src/episode.cpp
  src/map_quality.cpp
  src/room_tour.cpp
  src/changed_maze.cpp
  src/detour.cpp
  src/results_file.cpp
  src/harness.cpp
  src/summary.cpp
  src/gnuplot.cpp
  src/html.cpp
  src/report.cpp
  src/report_tables.cpp
  src/report_figures.cpp
  src/report_robustness.cpp
  src/report_names.cpp
  src/published.cpp
)
target_include_directories(haif_eval PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(haif_eval PUBLIC haif_baselines haif_agent_interface haif_perturb haif_env haif_core Threads::Threads PRIVATE OpenSSL::Crypto)
# The aliasing suite's default map ships with the sources.
# On the one file that reads it: an absolute path in every file's flags would keep ccache from
# serving another clone (CMakeLists.txt, "ccache"); the file compiles outside the unity batches.
set_source_files_properties(src/suite.cpp PROPERTIES COMPILE_DEFINITIONS "HAIF_MAP_DIR=\"${PROJECT_SOURCE_DIR}/env/maps\"")
haif_target_defaults(haif_eval)
