haif_add_test_suite(haif_core_tests
  SOURCES test_config.cpp test_knobs.cpp test_rng.cpp test_hash.cpp test_files.cpp test_image.cpp test_video.cpp test_faults.cpp
  LIBS haif_core)
