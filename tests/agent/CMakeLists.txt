# The haif agent needs the LibTorch layer; without it (HAIF_WITH_TORCH=OFF) these tests are not built.
if(TARGET haif_active)
  haif_add_test_suite(haif_agent_tests
    SOURCES test_tile_reader.cpp test_agent_config.cpp test_haif_agent.cpp test_map_matcher.cpp test_free_energy.cpp
            test_policies.cpp test_places.cpp test_relocation.cpp test_predicted_floor.cpp test_predicted_rooms.cpp
            test_step_owners.cpp test_paper_guard.cpp test_learned_cells.cpp
    LIBS haif_active haif_models haif_eval haif_perturb haif_baselines haif_agent_interface haif_env haif_core nlohmann_json::nlohmann_json)
  # The free-energy terms, policies, places and relocation are private to the agent library; their
  # tests read its headers.
  target_include_directories(haif_agent_tests PRIVATE ${PROJECT_SOURCE_DIR}/agent/active/src)
endif()
