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
