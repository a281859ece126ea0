add_library(haif_sweep
  src/spec.cpp
  src/store.cpp
  src/execute.cpp
  src/collect.cpp
  src/slurm.cpp
  src/sweep_report.cpp
  src/sweep_figures.cpp
  src/checkpoint_quality.cpp
)
target_include_directories(haif_sweep PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(haif_sweep PUBLIC haif_eval haif_agent_interface haif_env haif_core)
haif_target_defaults(haif_sweep)
