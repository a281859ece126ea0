haif_add_test_suite(haif_env_tests
  SOURCES
    fixture_loader.cpp
    test_reference_fixtures.cpp
    test_visibility.cpp
    test_maze_properties.cpp
    test_environment.cpp
    test_map_file.cpp
    test_maze_config.cpp
    test_coverage.cpp
    test_grid_search.cpp
    test_view_update.cpp
    test_vector_replay.cpp
    test_perturb_spec.cpp
    test_view_perturbation.cpp
    test_odometry_drift.cpp
  LIBS haif_env haif_vector_env haif_perturb)
