add_library(haif_eval
  src/suite.cpp
  src/episode.cpp
  src/map_quality.cpp
  src/results_file.cpp
  src/harness.cpp
  src/summary.cpp
  src/gnuplot.cpp
  src/html.cpp
  src/report.cpp
  src/report_tables.cpp
  src/report_figures.cpp
  src/report_names.cpp
  src/published.cpp
)
target_include_directories(haif_eval PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(haif_eval PUBLIC haif_baselines haif_agent_interface haif_perturb haif_env haif_core Threads::Threads PRIVATE OpenSSL::Crypto)
# The aliasing suite's default map ships with the sources.
target_compile_definitions(haif_eval PRIVATE HAIF_MAP_DIR="${PROJECT_SOURCE_DIR}/env/maps")
haif_target_defaults(haif_eval)
