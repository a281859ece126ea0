haif_add_test_suite(haif_eval_tests
  SOURCES test_oracle.cpp test_baselines.cpp test_harness.cpp test_report.cpp test_map_quality.cpp
  LIBS haif_eval haif_baselines haif_agent_interface haif_env haif_core nlohmann_json::nlohmann_json)
