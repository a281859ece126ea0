haif_add_test_suite(haif_env_tests
  SOURCES
    fixture_loader.cpp
    test_reference_fixtures.cpp
  LIBS haif_env)
