# The haif agent needs the LibTorch layer; without it (HAIF_WITH_TORCH=OFF) these tests are not built.
if(TARGET haif_active)
  haif_add_test_suite(haif_agent_tests
    SOURCES test_tile_reader.cpp test_agent_config.cpp test_haif_agent.cpp test_map_matcher.cpp
    LIBS haif_active haif_models haif_eval haif_baselines haif_agent_interface haif_env haif_core nlohmann_json::nlohmann_json)
  # The relocation's map matching is private to the agent library; its tests read its header.
  target_include_directories(haif_agent_tests PRIVATE ${PROJECT_SOURCE_DIR}/agent/active/src)
endif()
