# Needs the LibTorch layer; a HAIF_WITH_TORCH=OFF build has no haif_training and skips this folder.
if(NOT TARGET haif_training)
  return()
endif()
haif_add_torch_tests(
  SOURCES test_collector.cpp test_ego_training.cpp test_ego_scores.cpp test_place_confusion.cpp test_allo_training.cpp test_view_training.cpp
  LIBS haif_training)
