haif_add_test_suite(haif_cli_tests
  SOURCES test_cli.cpp test_export.cpp
  LIBS haif_core nlohmann_json::nlohmann_json)
