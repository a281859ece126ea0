# Unit tests on synthetic input, the integration test in real mazes (haif_env, ground-truth
# rooms, no neural model) and the command line.
haif_add_test_suite(haif_cogmap_tests
  SOURCES
    test_pose_cells.cpp
    test_view_cells.cpp
    test_cognitive_map.cpp
    test_map_file.cpp
    test_integration.cpp
    test_render.cpp
    test_cli.cpp
  LIBS haif_cogmap haif_baselines haif_env)
