haif_add_test_suite(haif_eval_tests
  SOURCES test_oracle.cpp test_baselines.cpp test_harness.cpp test_report.cpp test_map_quality.cpp test_room_tour.cpp test_repaint.cpp test_door_closes.cpp test_detour.cpp test_perturbed_episodes.cpp
    test_perturb_cli.cpp
  LIBS haif_eval haif_baselines haif_agent_interface haif_perturb haif_env haif_core nlohmann_json::nlohmann_json)
if(TARGET haif_active)
  # `haif run` (test_perturb_cli.cpp) exists only with the agent.
  target_compile_definitions(haif_eval_tests PRIVATE HAIF_HAS_AGENT=1)
endif()
