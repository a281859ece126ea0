haif_add_test_suite(haif_sweep_tests
  SOURCES test_sweep_spec.cpp test_sweep_runs.cpp test_slurm_script.cpp test_sweep_perturb.cpp test_checkpoint_quality.cpp
  LIBS haif_sweep haif_baselines haif_eval haif_agent_interface haif_perturb haif_core nlohmann_json::nlohmann_json)
if(TARGET haif_active)
  target_compile_definitions(haif_sweep_tests PRIVATE HAIF_HAS_AGENT=1)
endif()
if(TARGET haif_rl)
  target_compile_definitions(haif_sweep_tests PRIVATE HAIF_HAS_RL=1)
endif()

# The Slurm executor against a real one-node Slurm on this machine (the script starts the daemons
# and stops them by pid). Needs root to install and start them; skips (77) without it.
add_test(NAME sweep.real_slurm
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/real_slurm_test.sh $<TARGET_FILE:haif> ${CMAKE_CURRENT_BINARY_DIR}/real_slurm)
set_tests_properties(sweep.real_slurm PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77 WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
