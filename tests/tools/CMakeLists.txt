# test_export.cpp exercises `haif export`, a learning command: built only with the LibTorch layer.
if(TARGET haif_training)
  haif_add_test_suite(haif_cli_tests
    SOURCES test_cli.cpp test_export.cpp
    LIBS haif_core nlohmann_json::nlohmann_json)
  target_compile_definitions(haif_cli_tests PRIVATE HAIF_HAS_LEARNING=1)
else()
  haif_add_test_suite(haif_cli_tests
    SOURCES test_cli.cpp
    LIBS haif_core nlohmann_json::nlohmann_json)
endif()

# The fault-injection grid (tools/faults.sh, docs/TESTING.md): every long command of this build
# under SIGKILL, SIGTERM, a second writer and a full disk (the last needs root, as CI runs).
add_test(NAME faults COMMAND bash ${PROJECT_SOURCE_DIR}/tools/faults.sh $<TARGET_FILE:haif> ${CMAKE_CURRENT_BINARY_DIR}/faults)
# The longest entry (~60 s): started first, so that the others fill the second core beside it
# instead of waiting behind it at the end (CTest orders a fresh build by COST).
set_tests_properties(faults PROPERTIES LABELS faults TIMEOUT 900 COST 1000 WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
